"""scpi_emulator: a waveform generator answering SCPI on a loopback TCP port (not implemented yet)."""
import argparse
import sys


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog='scpi_emulator', description='a waveform generator answering SCPI on a loopback TCP port')
    parser.parse_args(argv)
    print('scpi_emulator: not implemented yet', file=sys.stderr)
    return 2


if __name__ == '__main__':
    sys.exit(main())
