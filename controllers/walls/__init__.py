"""The Walls domain's control system: TeamBots' motor-schema demo ``SchemaDemo`` for an N150."""
