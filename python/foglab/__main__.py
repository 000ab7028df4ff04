"""python3 -m foglab study STUDY.toml [...]: the study runner (foglab.study; docs/studies.md)."""
import sys

USAGE = "usage: python3 -m foglab study STUDY.toml [--help]"


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if not argv or argv[0] in ("-h", "--help"):
        print(USAGE)
        return 0 if argv else 2
    if argv[0] != "study":
        print(f"foglab: unknown command {argv[0]!r}; {USAGE}", file=sys.stderr)
        return 2
    from .study import main as study_main

    return study_main(argv[1:])


if __name__ == "__main__":
    sys.exit(main())
