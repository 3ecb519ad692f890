"""The stock TeamBots forage control systems, and the Walls domain's demo.

* :class:`~tbsim.controllers.forage.forage.Forage` — ``Domains/Forage/forage`` (forage spec §5);
* :class:`~tbsim.controllers.forage.aaai97.ForageAAAI97` — ``Domains/ForageAAAI97/forage`` (§6);
* :class:`~tbsim.controllers.forage.walls.WallsSchemaDemo` — a stand-in for ``Domains/Walls/
  SchemaDemo`` (not specified; tbsim's own motor-schema demo).

Both TeamBots teams are a class named ``forage`` in the default package of their domain
directory; :mod:`.stock` registers them as ``Forage.forage`` (alias ``forage``) and
``ForageAAAI97.forage``.
"""
