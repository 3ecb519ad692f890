"""Capture the flag (TeamBots' ``Domains/CTF``): the ``CaptureSim`` robot and the trial's score."""
