"""Command groups of the ``openheart`` CLI: one module each, with ``register(subparsers)``."""
