// tbsim test scene: rescue vans pushing people, swirling round obstacles, on and off terrain
bounds -50 150 -50 50
seed 7
timestep 100
object EDU.gatech.cc.is.simulation.AttractorSim 0 0.3 0 0.1 x0000FF x000000 0
object EDU.cmu.cs.coral.simulation.AttractorPersonSim 15 -0.5 0 1 x0000c0 xc00000 0
object EDU.gatech.cc.is.simulation.ObstacleSim 40 3.2 0 0.5 xC0C0C0 x000000 2
linearobject EDU.cmu.cs.coral.simulation.HighwaySim -30 0 60 0 3 x009000 x000000 2
linearobject EDU.cmu.cs.coral.simulation.SlowTerrainSim 20 -20 20 20 2 xB0B000 x000000 2
robot EDU.gatech.cc.is.abstractrobot.RescueVanSim goeast -20 0 0 x000000 xFF0000 2
robot EDU.gatech.cc.is.abstractrobot.RescueVanSim goeast -28 1 0.3 x000000 xFF0000 2
object EDU.gatech.cc.is.simulation.ObstacleSim 70 -3 0 0.3 xC0C0C0 x000000 2
linearobject EDU.cmu.cs.coral.simulation.ImpassableTerrainSim 95 -30 95 30 2 x0000B0 x000000 2
