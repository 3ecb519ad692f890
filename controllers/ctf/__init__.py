"""The stock capture-the-flag control systems (TeamBots' ``Domains/CTF``).

* :class:`~tbsim.controllers.ctf.capture.CaptureRed` — ``capturered``: fetch red flags (class 0)
  from the east and bring them to the red bin at (−10, 0);
* :class:`~tbsim.controllers.ctf.capture.CaptureBlue` — ``captureblue``: fetch blue flags
  (class 1) from the west and bring them to the blue bin at (10, 0);
* :class:`~tbsim.controllers.ctf.capture.HarrassBlue` — ``harrassblue``: chase the red robots
  (class 2) while pulled towards the red bin.

:mod:`.stock` registers them as ``CTF.capturered`` (alias ``capturered``) and so on.
"""
