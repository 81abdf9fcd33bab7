"""One exception tree for the whole project.

Every error a user can cause (a bad file, a bad message, a bad flag) is an
``OpenHeartError`` whose message says what was wrong and what to do; the CLI turns
these into a one-line message and a non-zero exit code instead of a traceback.
"""

from __future__ import annotations


class OpenHeartError(Exception):
    """Base of every error the project raises on purpose."""


class RobotDescriptionError(OpenHeartError):
    """The robot description (URDF, mesh, joint table) is missing or malformed."""


class ObjectFileError(OpenHeartError):
    """An articulated-object file (model or annotation) is missing or malformed."""


class MessageError(OpenHeartError, ValueError):
    """A message (on the wire or in memory) failed validation: size, version, shape, finiteness."""


class ConfigError(OpenHeartError):
    """A configuration value is out of range or inconsistent."""


class CheckpointError(OpenHeartError):
    """A checkpoint is missing, unreadable, or does not match the config."""
