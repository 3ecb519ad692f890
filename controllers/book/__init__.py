"""The Book domain's control systems (the exercises of Balch's TeamBots chapter): GainsDemo and
GainsDemo2, SchemaDemo with gains the user sets in a window (read from options headless)."""
