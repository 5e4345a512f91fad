"""tools/joint_range.py: each limited coordinate's largest excursion past its limits, by hand."""

import numpy as np

from hydrowalk.model.character import load_character
from tests.tools_loader import load_tool


class _Model:
    """The two slices the tool reads, on the Bip's joint order (one position per DOF, no base)."""

    def __init__(self) -> None:
        self.spec = load_character()
        self._start, n = {}, 0
        for j in self.spec.joints:
            self._start[j.name] = (n, n + j.num_dofs)
            n += j.num_dofs

    def position_slice(self, name: str) -> slice:
        return slice(*self._start[name])


def test_excursions_are_the_largest_distance_past_either_limit_per_coordinate():
    tool = load_tool("joint_range")
    model = _Model()
    n = sum(j.num_dofs for j in model.spec.joints)
    q = np.zeros((3, n))
    hip = model.position_slice("l_hip").start
    ankle = model.position_slice("r_ankle").start
    q[0, hip + 2] = 1.3  # twist 0.3 past the upper limit 1.0
    q[1, hip + 2] = -0.45  # 0.2 past the lower -0.25
    q[2, ankle + 1] = -0.85  # 0.1 past -0.75
    q[:, model.position_slice("l_knee").start] = 9.0  # a hinge: the plant's, not listed
    past = tool.excursions(model, q)
    assert "l_knee" not in past and set(past) == {j.name for j in model.spec.joints if j.type in ("ball", "universal")}
    assert past["l_hip"] == [0.0, 0.0, 0.3]
    assert past["r_ankle"] == [0.0, 0.1]
    assert all(v == [0.0] * len(v) for k, v in past.items() if k not in ("l_hip", "r_ankle"))
