"""The Network domain (TeamBots' ``Domains/Network``): ``NetNodeSim``, a motionless radio node."""
