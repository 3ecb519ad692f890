// Cye robots driven by ControlCye into every kind of obstacle (tbsim's test scene, not TeamBots').
bounds -3 3 -2 4
seed 3
maxtimestep 200
windowsize 500 500
background xFFFFFF
robot EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim ControlCye -2.9 -1.0 0 x000000 xFF0000 2
robot EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim ControlCye 0.9 0.0 0 x000000 xFF0000 2
robot EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim ControlCye 1.0 1.4 0.6 x000000 xFF0000 2
robot EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim ControlCye -1.2 3.0 0 x000000 xFF0000 2
robot EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim ControlCye 0.1 3.05 3.14159 x000000 xFF0000 2
robot EDU.cmu.cs.coral.abstractrobot.SimpleCyeSim ControlCye -1.0 1.2 1.5708 x000000 xFF0000 2
object EDU.gatech.cc.is.simulation.ObstacleSim -2.0 -1.0 0 0.30 xC0C0C0 x000000 2
object EDU.gatech.cc.is.simulation.ObstacleSim 2.0 2.0 0 0.10 xC0C0C0 x000000 2
object EDU.gatech.cc.is.simulation.ObstacleSim 2.3 1.8 0 0.30 xC0C0C0 x000000 2
object EDU.cmu.cs.coral.simulation.PolygonObstacleSim 2.0 0.0 0.7 0.3 xC0C0C0 x000000 2
linearobject EDU.cmu.cs.coral.simulation.LinearObstacleSim -2.0 2.2 0.0 2.2 0.05 x00FF00 x000000 2
