"""The stock TeamBots forage control systems.

* :class:`~tbsim.controllers.forage.forage.Forage` — ``Domains/Forage/forage`` (forage spec §5);
* :class:`~tbsim.controllers.forage.aaai97.ForageAAAI97` — ``Domains/ForageAAAI97/forage`` (§6);

Both TeamBots teams are a class named ``forage`` in the default package of their domain
directory; :mod:`.stock` registers them as ``Forage.forage`` (alias ``forage``) and
``ForageAAAI97.forage``.
"""
