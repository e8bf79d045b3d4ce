# SPDX-License-Identifier: MIT
"""b720's exceptions (the C++ module raises these)."""


class ScenarioError(ValueError):
    """A scenario or campaign the loader refused, with the loader's located text.

    ``str(e)`` is the same ``file:line:column: error: ...`` text ``b720 run`` prints;
    ``file``, ``line``, ``column`` (1-based), ``key`` (the YAML key, may be empty) and
    ``message`` are its parts.
    """

    def __init__(self, text, file="", line=0, column=0, key="", message=""):
        super().__init__(text)
        self.file = file
        self.line = line
        self.column = column
        self.key = key
        self.message = message
