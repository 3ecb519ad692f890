"""One module per ``tbsim`` sub-command.

Each module defines ``register(subparsers)`` that adds its parser and sets ``func`` to a handler
``func(args) -> int`` (the exit status). :mod:`tbsim.cli` lists the modules in ``COMMANDS``.
"""
