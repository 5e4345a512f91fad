"""What a block factory receives when the diagram builder makes its system."""

import dataclasses
from typing import TYPE_CHECKING, Any

from pydrake.geometry import Meshcat, SceneGraph
from pydrake.multibody.plant import MultibodyPlant
from pydrake.systems.framework import DiagramBuilder

from hydrowalk.environment import Environment
from hydrowalk.model.plant import CharacterModel

if TYPE_CHECKING:
    from hydrowalk.control.skeleton import Skeleton
    from hydrowalk.model.tree import PlantTree


@dataclasses.dataclass
class BuildContext:
    """Read-only handles for block factories: ``factory(config, ctx) -> System``.

    Factories may read the plant (finalized) to precompute arrays and may create
    their own plant contexts, but must not connect ports themselves: the builder
    wires ports by name. ``slot`` is the block's key in the diagram file, used as
    the system's name and in error messages as ``source: blocks.<slot>``.
    ``skeleton`` is the character's index arrays, built once per diagram and shared
    by every block (read-only); ``tree`` the plant's kinematic tree (``PlantTree``), likewise
    built once and shared; each None where a caller builds a single block by hand.
    """

    builder: DiagramBuilder
    plant: MultibodyPlant
    scene_graph: SceneGraph
    model: CharacterModel
    environment: Environment
    scenario: Any
    meshcat: Meshcat | None
    slot: str
    source: str
    skeleton: "Skeleton | None" = None
    tree: "PlantTree | None" = None
