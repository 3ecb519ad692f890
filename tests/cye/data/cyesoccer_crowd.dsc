// CyeSoccer crowded: three GoToBall Cyes, two balls, discs and a polygon (tbsim test scene).
bounds -6 6 -4 4
seed 10
time 1.0 // go 2x real time
timeout 600000 // ten seconds
maxtimestep 50 // 1/10th of a second
background xFFFFFF
windowsize 511 350
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim -4.5 2.525 4.5 2.525 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim 4.5 -2.525 -4.5 -2.525 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim -4.525 1.0 -4.525 2.5 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim -4.525 -1.0 -4.525 -2.5 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim 4.525 2.5 4.525 1.0 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim 4.525 -2.5 4.525 -1.0 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim -4.525 1.0 -4.925 1.0 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim -4.925 1.0 -4.925 -1.0 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim -4.525 -1.0 -4.925 -1.0 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim 4.525 1.0 4.925 1.0 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim 4.925 1.0 4.925 -1.0 0.025 x00FF00 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim 4.525 -1.0 4.925 -1.0 0.025 x00FF00 x000000 2
object EDU.gatech.cc.is.simulation.ObstacleSim -3.5 -2 0 0.25 xC0C0C0 x000000 2
object EDU.gatech.cc.is.simulation.ObstacleSim 0.5 -1 0 0.25 xC0C0C0 x000000 2
object EDU.gatech.cc.is.simulation.ObstacleSim 3.5 2.0 0 0.25 xC0C0C0 x000000 2
object EDU.cmu.cs.coral.simulation.PolygonObstacleSim 2.0 0.0 0.7 0.3 xC0C0C0 x000000 2
object CyeBallNoiseSim 0 0 0 0.1 xFF0000 x000000 3
object CyeBallSim 0 0 0 0.1 x0000FF x000000 3
robot EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim GoToBall 0 0 0 x000000 x0000FF 0
robot EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim GoToBall -2 1 0 x000000 x0000FF 0
robot EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim GoToBall 2 -1 3.14 x000000 x0000FF 0
