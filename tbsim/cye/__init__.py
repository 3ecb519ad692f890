"""The Cye robots of TeamBots 2.0e (CMU's ``EDU.cmu.cs.coral`` classes): the two-wheeled Cye with
its towed trailer (``SimpleCyeSim``) and the CyeSoccer domain's balls (``CyeBallSim``,
``CyeBallNoiseSim``)."""
