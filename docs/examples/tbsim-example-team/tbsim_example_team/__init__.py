"""An example tbsim team package: a striker that chases and kicks, and a goalie that guards."""
