"""The chaos test of the suite (test/test_driver_chaos.py), run longer by hand: the same code, test/driver_chaos.py.

    source scripts/ros_env.sh && nice -n 10 python bench/chaos.py --seed 7 --seconds 300

Starts both emulators, two drivers and two controllers in a ROS domain of its own, attacks them for --seconds,
checks the invariants at the devices, prints what it ran and saw (with the load average) and exits 1 if an
invariant broke. Logs and output logs stay in --out (default: a new folder under /tmp).
"""
import argparse
import os
import random
import sys
import tempfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / 'test'))
os.environ.setdefault('FOOTPAD_TEST_DOMAIN_ID', str(random.randint(120, 200)))

from driver_chaos import Chaos, summary  # noqa: E402  (conftest, imported by it, reads the domain above)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--seed', type=int, default=1)
    parser.add_argument('--seconds', type=float, default=120.0, help='length of the chaos (set-up and checks come on top)')
    parser.add_argument('--out', type=Path, help='folder for the logs (default: a new one under /tmp)')
    args = parser.parse_args(argv)
    if not 1.0 <= args.seconds <= 86400.0:
        parser.error('--seconds must be between 1 and 86400')
    out = args.out or Path(tempfile.mkdtemp(prefix=f'chaos-{args.seed}-'))
    print(f'chaos: logs in {out}, ROS domain {os.environ["ROS_DOMAIN_ID"]}', flush=True)
    chaos = Chaos(args.seed, args.seconds, out)
    chaos.run()
    print(summary(chaos))
    print(f'load average {" ".join(f"{x:.2f}" for x in os.getloadavg())}')
    for failure in chaos.failures:
        print(f'FAILED: {failure}')
    print(f'chaos seed {args.seed}, {args.seconds:g} s: ' + (f'{len(chaos.failures)} invariant(s) broken'
                                                           if chaos.failures else 'every invariant held'))
    return 1 if chaos.failures else 0


if __name__ == '__main__':
    sys.exit(main())
