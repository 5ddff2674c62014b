"""calibrate: fit the controller's turning-radius lookup (not implemented yet)."""
import argparse
import sys


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='calibrate', description='fit the controller's turning-radius lookup')
    parser.parse_args(argv)
    print('calibrate: not implemented yet', file=sys.stderr)
    return 2


if __name__ == '__main__':
    sys.exit(main())
