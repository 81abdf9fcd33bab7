"""The simulator, controller and planner as services.

* :mod:`~openheart.services.sim`, :mod:`~openheart.services.controller`,
  :mod:`~openheart.services.planner`: each a transport-free node (the logic) plus the loop
  that runs it as a process over a :class:`~openheart.transport.Bus`.
* :mod:`~openheart.services.inprocess`: the same nodes composed in one process, no
  transport: :class:`~openheart.services.inprocess.Episode` (training, evaluation, tests).
* :mod:`~openheart.services.launcher`: ``openheart run`` (start all three, run an episode,
  stop them).
* :mod:`~openheart.services.bench`: ``openheart bench transport``.

``docs/services.md`` describes the lockstep protocol; ``docs/wire-format.md`` the bytes.
"""
