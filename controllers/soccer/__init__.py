"""SoccerBots control systems: TeamBots 2.0e's stock teams, registered under their .dsc names."""
