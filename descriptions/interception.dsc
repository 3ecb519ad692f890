// Leng & Lim (2011), scenario B: learning to intercept a kicked ball.
//
// One player (LearningInterceptor) on the stock SoccerBots field with the stock noisy ball. The
// InterceptionReferee object, LAST in this file so that it judges every step after all the
// physics, runs many episodes inside one kernel trial and puts ball and player back at the start
// after each one. The robot, ball and their physics are the unchanged SocSmallSim /
// GolfBallNoiseSim.
//
// EPISODE START (PAPER: "fixed points"; the values are DEFAULTs):
//   ball at (0.30, 0.30), kicked at 0.5 m/s on heading 180 deg (due West) through the ball's own
//   push, which adds SoccerBots' kick noise U[0, 0.1) rad (the paper's "environment noise")
//   player centre at (-0.50, -0.30), facing the ball, 1.0 m away
//   one warm-up step follows the launch, so the first observation has a ball velocity
//   ("randomise_launch true": speed ~ U[0.3, 0.5] m/s, heading 180 + U[-20, 20] deg, drawn from
//   the episode's seed, which derives from the run seed and the episode number)
// EPISODE END (DEFAULT):
//   intercept  player centre within 0.08 m of the ball centre (robot + ball radius)  reward 0
//   timeout    600 decisions (30 s) without it: a truncation (bootstrapped)          reward -0.1
//   every other step (50 ms, one decision)                                            reward -0.1
//   (PAPER: 0 when the ball is intercepted, -0.1 for each step.) Goals cannot end an episode:
//   the goal mouths act as walls, and SoccerBots' 60 s shot clock and stuck-ball reset are off.
// STATE (PAPER, definitions DEFAULT): distance ball->player [0,3.2] m (8 tiles), angle
// ball->player (8, wrapped), ball speed [0,0.6] m/s (10), ball heading (10, wrapped); speed and
// heading are one-step differences of the ball's position.
// ACTIONS (DEFAULT, the paper gives none): 11 headings, bearing to the ball + -75, -60, ..., 75
// deg, at full speed (0.3 m/s).
//
// LEARNER (every key can be overridden with --set KEY=VALUE or the tbsim learn flags):
//   Sarsa(lambda) with replacing traces (DEFAULT), alpha 0.007 and gamma 0.93 (the paper's best
//   cell of Table 1), lambda 0.9 and epsilon 0.1 (PAPER), 8 tilings (DEFAULT count).
//
//   tbsim run descriptions/interception.dsc --json
//   tbsim learn descriptions/interception.dsc --episodes 500 --runs 4 --out results/interception

bounds -1.47 1.47 -.8625 .8625
seed 1
timeout 9999999
maxtimestep 50
background x009000

dictionary episodes 200
dictionary max_steps 600
dictionary reward_intercept 0
dictionary reward_step -0.1
dictionary randomise_launch false
dictionary goal_walls true
dictionary algorithm sarsa
dictionary traces replacing
dictionary alpha 0.007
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

robot EDU.gatech.cc.is.abstractrobot.SocSmallSim LearningInterceptor -0.5 -0.3 0 xEAEA00 xFFFFFF 1

object tbsim.scenarios.InterceptionReferee 0 0 0 0 xFFFFFF x000000 0
