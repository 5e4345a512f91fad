"""Score each shipped gait on eq. (2) in diagrams/paper.yaml, then continue it there for one CMA-ES generation.

    python tools/reoptimize.py [score|continue|all]      # default all
    python tools/reoptimize_summary.py                   # then: summary.json and the table

One gait after the other on one worker. The continuation starts from the gait itself and scores it
as a candidate too (``cma.score_start``); the checks beside eq. (2) are the configs
``bench/results/reoptimize/continue_v<SPEED>.yaml`` (the 0.3 m/s gaits blended with the shipped
0.7 m/s gait of their height). Scores go to ``bench/results/reoptimize/scores/<gait>.json``, the
best candidate of each continuation to ``bench/results/reoptimize/<gait>.yaml``, checkpoints and
``result.json`` to ``controllers/logs/reoptimize/<gait>/`` (ignored by git). A gait whose score or
``result.json`` exists is skipped and a checkpoint is resumed, so rerunning continues where a
stopped run left off. The commands are the ones ``reoptimize_summary.py`` records, from the same
functions.
"""

import argparse
import datetime
import subprocess

from reoptimize_summary import REOPT, ROOT, WORK, continue_command, gaits, hydrowalk_argv, score_output

from hydrowalk.outputs import write_atomic


def _say(what: str, name: str) -> None:
    print(f"{datetime.datetime.now(datetime.timezone.utc):%H:%M:%S} {what} {name}", flush=True)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("what", nargs="?", choices=("score", "continue", "all"), default="all")
    what = parser.parse_args().what
    (REOPT / "scores").mkdir(parents=True, exist_ok=True)
    if what != "continue":
        for name, _v, _h in gaits():
            score = REOPT / "scores" / f"{name}.json"
            if score.exists() and score.stat().st_size:
                continue
            _say("score", name)
            write_atomic(score, score_output(name))
    if what != "score":
        for name, _v, _h in gaits():
            work = WORK / name
            if (work / "result.json").exists():
                continue
            command = hydrowalk_argv(continue_command(name)) + (["--resume"] if (work / "checkpoint.pkl").exists() else [])
            _say("continue", name)
            if subprocess.run(command, cwd=ROOT).returncode:
                return 1
    _say("done", "")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
