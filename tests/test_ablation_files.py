"""paper.yaml and coros2010.yaml differ in block tags, the stance knee in deep water and one start key: every ablation is a one-line change."""

import dataclasses

from hydrowalk.scenario import load_scenario


def test_paper_and_coros2010_have_the_same_slots_in_the_same_order():
    paper, coros = load_scenario("paper"), load_scenario("coros2010")
    assert list(paper.blocks) == list(coros.blocks)
    for slot in paper.blocks:
        a, b = paper.blocks[slot], coros.blocks[slot]
        if slot == "pd":
            # paper.yaml weakens the stance knee where buoyancy carries over 15 % of the weight
            # (docs/PAPER.md causes 15 and 20); coros2010.yaml, measured on dry ground, keeps the paper's PD.
            assert (a.stance_knee_weight_exponent, a.stance_knee_full_weight_share) == (2.0, 0.85)
            a = dataclasses.replace(
                a, stance_knee_weight_exponent=b.stance_knee_weight_exponent, stance_knee_full_weight_share=b.stance_knee_full_weight_share
            )
        if type(a) is type(b):
            assert a == b, f"slot {slot}: same tag !{type(a).__name__} but different settings"
    swapped = {slot for slot in paper.blocks if type(paper.blocks[slot]) is not type(coros.blocks[slot])}
    assert swapped == {"combiner", "foot_placement", "compensator", "velocity_controller"}
    assert paper.controllers == coros.controllers and paper.target == coros.target
    # Two start settings differ: paper.yaml starts moving at its target speed, which holds its
    # start in deep water, while coros2010.yaml keeps the 0.7 m/s its dry results were measured
    # with (it loses dry runs either way it is changed: docs/PAPER.md cause 18); and paper.yaml
    # walks in at 0.6 m/s before it moves to a run's own speeds (docs/ROBUSTNESS.md).
    assert paper.start.at_target_speed and not coros.start.at_target_speed
    assert dataclasses.replace(paper.start, at_target_speed=False, approach_speed=None) == coros.start


def test_the_shipped_optimizer_diagram_is_paper_yaml_with_one_reference():
    # A gait optimized in a diagram that differs from the one that walks it is optimized for the wrong
    # controller: paper_optimize_shipped.yaml must follow every change to paper.yaml but the combiner.
    paper, single = load_scenario("paper"), load_scenario("paper_optimize_shipped")
    assert list(paper.blocks) == list(single.blocks)
    for slot in paper.blocks:
        if slot == "combiner":
            assert type(paper.blocks[slot]).__name__ == "ReferenceCombiner"
            assert type(single.blocks[slot]).__name__ == "SingleReference"
        else:
            assert paper.blocks[slot] == single.blocks[slot], f"slot {slot}: paper_optimize_shipped.yaml differs from paper.yaml"
    # The walk-in (start.approach_speed) is left out: the optimizer measures a gait from the start at its own speed.
    assert (dataclasses.replace(paper.start, approach_speed=None), paper.controllers, paper.target, paper.environment, paper.plant) == (
        single.start,
        single.controllers,
        single.target,
        single.environment,
        single.plant,
    )
