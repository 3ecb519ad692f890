"""The control systems of TeamBots' Cye domains: ``Cye.ControlCye`` and ``CyeSoccer.GoToBall``."""
