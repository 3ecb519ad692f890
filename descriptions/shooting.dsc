// Leng & Lim (2011), scenario A: learning to shoot past a goalie.
//
// One West attacker (LearningShooter) and one East goalie (ScriptedGoalie) on the stock
// SoccerBots field, with the stock noisy ball. The ShootingReferee object, LAST in this file so
// that it judges every step after all the physics, runs many episodes inside one kernel trial:
// after each episode it records the outcome and puts the ball and robots at the next episode's
// start. The robots, ball and their physics are the unchanged SocSmallSim / GolfBallNoiseSim.
//
// EPISODE START (DEFAULT, the paper says only "in front of goal"; drawn in this order from the
// episode's seed, which derives from the run seed and the episode number):
//   ball at rest 0.4-0.8 m in front of the East goal line (x ~ U[0.57, 0.97]), y ~ U[-0.30, 0.30]
//   goalie centre on x = 1.27, y ~ U[-0.20, 0.20], facing north or south (towards the ball's y)
//   attacker centre 0.08 m behind the ball on the line goal centre -> ball, facing the goal centre
// EPISODE END (DEFAULT):
//   goal      the ball's centre crosses the goal line inside the mouth (|y| < 0.25)  reward +100
//   saved     the goalie's centre comes within 0.08 m of the ball's centre          reward 0
//   wide      the end wall turns the ball back outside the mouth                    reward 0
//   stopped   after the kick the ball comes to rest (speed < 0.005 m/s)             reward 0
//   own_goal  the ball scores at the other end                                      reward 0
//   timeout   200 decisions (10 s) without an end: a truncation (bootstrapped)      reward -1
//   every other step (50 ms, one decision)                                          reward -1
//   (PAPER eq. 12: +100 for a goal, -1 per step, 0 for a miss; the terminal step pays +100 or 0
//   instead of -1.) SoccerBots' 60 s shot clock and stuck-ball reset are off between episodes.
// STATE (PAPER, definitions DEFAULT): distance ball->goal [0,1.5] m (8 tiles), distance
// ball->goalie [0,1.5] m (8), angle ball->goal [-90,90] deg (10), angle ball->goalie (10).
// ACTIONS (PAPER): 19 kick directions -27, -24, ..., 27 deg from the direction ball->goal centre,
// carried out by an aim-and-kick behaviour (kick once aligned within 1.5 deg and canKick()).
// GOALIE (DEFAULT): tracks the ball's y clipped to the posts at up to 0.3 m/s; "goalie patrol"
// bounces between the posts instead.
//
// LEARNER (every key can be overridden with --set KEY=VALUE or the tbsim learn flags):
//   Sarsa(lambda) with replacing traces, alpha 0.1 (the paper's alpha, summed over the tilings),
//   gamma 0.93 and lambda 0.9 (DEFAULTs, the paper gives none for shooting), epsilon 0.1 (PAPER),
//   8 tilings of the 8x8x10x10 grid with random offsets (DEFAULT count).
//
//   tbsim run descriptions/shooting.dsc --json            # 200 episodes, summary in the JSON
//   tbsim learn descriptions/shooting.dsc --episodes 500 --runs 4 --out results/shooting

bounds -1.47 1.47 -.8625 .8625
seed 1
timeout 9999999
maxtimestep 50
background x009000

dictionary episodes 200
dictionary max_steps 200
dictionary reward_goal 100
dictionary reward_miss 0
dictionary reward_step -1
dictionary goalie tracking
dictionary algorithm sarsa
dictionary traces replacing
dictionary alpha 0.1
dictionary gamma 0.93
dictionary lambda 0.9
dictionary epsilon 0.1
dictionary tilings 8

object EDU.gatech.cc.is.simulation.SocFieldSmallSim 0 0 0 0 x009000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim 2.047 -1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.ObstacleInvisibleSim -2.047 -1.4396 0 1.0 x000000 x000000 0
object EDU.gatech.cc.is.simulation.GolfBallNoiseSim 0 0 0 0.02 xF0B000 x000000 3

// the attacker (West, attacks the East goal); x < 0 only chooses the side
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim LearningShooter -0.5 0 0 xEAEA00 xFFFFFF 1
// the goalie (East)
robot EDU.gatech.cc.is.abstractrobot.SocSmallSim ScriptedGoalie 1.2 0 0 xFF0000 x0000FF 2

object tbsim.scenarios.ShootingReferee 0 0 0 0 xFFFFFF x000000 0
