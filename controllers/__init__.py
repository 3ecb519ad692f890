"""Stock TeamBots control systems (teams) and learning controllers, registered as tbsim plugins.

This folder is the package ``tbsim.controllers`` (setup.cfg maps it); imported under any other
name its classes would be second copies that fail ``isinstance`` checks, so that is refused.
"""

if __name__ != "tbsim.controllers":
    raise ImportError(f"import this package as tbsim.controllers, not {__name__}")
