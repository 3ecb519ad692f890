timeout 1000
object EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0
object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim SchemaDemo -0.5 0 1e17 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim SchemaDemo 0.5 0 0 xFF0000 x0000FF 2
