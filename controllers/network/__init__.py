"""The stock Network control systems (TeamBots' ``Domains/Network``): ``DumbNodeGen`` passes one
message around a three-node ring at random, ``DumbNode`` does nothing."""
