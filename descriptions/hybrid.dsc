// A SoccerBots game with the hybrid team of Leng & Lim (2011), Fig. 4(b), on the East side
// (tbsim.controllers.hybrid; its options are hybrid_* keys, see docs/hybrid.md) against the
// stock BasicTeam on the West. The field, ball and kick-off positions are robocup.dsc's.
//
//   tbsim run descriptions/hybrid.dsc
//   tbsim run descriptions/hybrid.dsc --set hybrid_skills=scripted
//   SoccerParallelEnv("hybrid", west=5, east=0)   # five PettingZoo agents vs the hybrid team

bounds -1.47 1.47 -.8625 .8625
seed 3
time 1.0
timeout 600000
maxtimestep 50
background x009000
dictionary hybrid_skills learned
object EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 1.4396 0 1.0 
	x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 1.4396 0 1.0
	x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 -1.4396 0 1.0
	x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 -1.4396 0 1.0 
	x000000 x000000 0
object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 
	xF0B000 x000000 3
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam
	-1.2  0    0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam
	-.5   0    0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam
	-.15  .5   0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam
	-.15  0    0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim BasicTeam
	-.15  -.5  0 xEAEA00 xFFFFFF 1
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim HybridTeam
	 1.2  0    0 xFF0000 x0000FF 2
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim HybridTeam
	 .5   0    0 xFF0000 x0000FF 2
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim HybridTeam
	 .15  .5   0 xFF0000 x0000FF 2
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim HybridTeam
	 .15  0    0 xFF0000 x0000FF 2
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim HybridTeam
	 .15  -.5  0 xFF0000 x0000FF 2
