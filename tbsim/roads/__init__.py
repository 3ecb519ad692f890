"""The Roads domain: the RescueVanSim robot and its control-system base class.

The road and terrain strips it drives on live in :mod:`tbsim.objects.terrain`; the stock Roads
control systems (goeast, gorescue, gorescue2) in :mod:`tbsim.controllers.roads`.
"""
