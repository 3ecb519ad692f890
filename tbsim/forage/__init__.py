"""The forage domain: Nomad 150 robots (SimpleN150Sim, MultiForageN150Sim) and their control bases.

The objects they forage among (attractors, bins, squiggle balls, walls, polygons, terrain) live in
:mod:`tbsim.objects`; the stock forage teams in :mod:`tbsim.controllers.forage`.
"""
