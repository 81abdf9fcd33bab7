"""The simulator, controller and planner as services.

* :mod:`~openheart.services.simnode` and the ``*Node`` classes of
  :mod:`~openheart.services.controller` and :mod:`~openheart.services.planner`: the logic,
  transport-free; :mod:`~openheart.services.schedule`: the step order they all follow.
* :mod:`~openheart.services.sim`, :mod:`~openheart.services.controller`,
  :mod:`~openheart.services.planner`: each node's loop as a process over a
  :class:`~openheart.transport.Bus` (Zenoh).
* :mod:`~openheart.services.inprocess`: the nodes composed in one process, no transport:
  :class:`~openheart.services.inprocess.Episode` (training, evaluation, tests);
  :mod:`~openheart.services.local`: the service loops as threads over an in-memory bus.
* :mod:`~openheart.services.launcher`: ``openheart run`` (start all three, run an episode,
  stop them); :mod:`~openheart.services.bench`: ``openheart bench transport``.

``docs/services.md`` describes the protocol and the clocks; ``docs/wire-format.md`` the bytes.
"""
