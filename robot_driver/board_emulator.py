"""board_emulator: the untethered board's firmware as a program on a pty or TCP port (not implemented yet)."""
import argparse
import sys


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='board_emulator', description='the untethered board's firmware as a program on a pty or TCP port')
    parser.parse_args(argv)
    print('board_emulator: not implemented yet', file=sys.stderr)
    return 2


if __name__ == '__main__':
    sys.exit(main())
