"""The Roads domain's control systems for rescue vans: goeast, gorescue and gorescue2."""
