"""Stock TeamBots control systems (teams) and learning controllers, registered as tbsim plugins."""
