"""``ConnectedInputs``: optional input ports that answer "do you have a value?" without a framework call.

Drake's ``InputPort.HasValue`` evaluates the upstream output to answer (one Python-C++
crossing and a cache lookup per call, on every evaluation of every output that asks). An
input that the diagram builder connected always has a value, so the builder reports the
names it connected (``set_connected_inputs``) and ``has_input`` answers True for those from a
dictionary. Any other input (not connected, or the block built on its own, e.g. with fixed
input values in a test) is asked through ``HasValue`` as before, so the answer is always
Drake's.
"""

from pydrake.systems.framework import Context, InputPort


class ConnectedInputs:
    """Mixin for LeafSystems with optional inputs (see the module docstring)."""

    _connected_input_ids: frozenset[int] = frozenset()

    def set_connected_inputs(self, names: set[str] | frozenset[str]) -> None:
        """Called by the diagram builder with the names of the inputs it connected."""
        ports = []
        for value in vars(self).values():  # ports held directly or in a list or dict
            items = value.values() if isinstance(value, dict) else value if isinstance(value, (list, tuple)) else (value,)
            ports += [item for item in items if isinstance(item, InputPort)]
        # Keyed by the identity of the port objects this system holds (alive as long as it is).
        self._connected_input_ids = frozenset(id(port) for port in ports if port.get_name() in names)

    def has_input(self, port: InputPort, context: Context) -> bool:
        """Whether ``port`` has a value in ``context`` (``port.HasValue`` unless known to be connected)."""
        return id(port) in self._connected_input_ids or port.HasValue(context)
