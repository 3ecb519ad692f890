"""The SoccerBots world: the SocSmall robot, the ball/referee and the field."""
