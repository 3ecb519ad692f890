// tbsim test scene: a rescue van fetching people (the test's own control system d3pickup)
bounds -1000 1000 -1000 1000
seed 5
timestep 100
object EDU.cmu.cs.coral.simulation.AttractorHurtPersonSim 500 300 0 1 x0000c0 xc00000 0
robot EDU.gatech.cc.is.abstractrobot.RescueVanSim d3pickup 0 0 0 xFFFFFF x0000c0 2
object EDU.cmu.cs.coral.simulation.AttractorPersonSim 300 -200 0 1 x0000c0 xc00000 0
object EDU.cmu.cs.coral.simulation.AttractorHurtPersonSim 520 310 0 1 x0000c0 xc00000 0
