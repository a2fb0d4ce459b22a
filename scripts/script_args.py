"""The command-line handling the Python scripts under scripts/ share: --help
prints the script's description, and a malformed command line ends it with
exit status 2, a message naming what was wrong and the usage line (the line
of the description that starts with "Usage:")."""
import sys


def usage_line(doc):
    """The line of doc that starts with "Usage:"."""
    return next(line for line in doc.strip().splitlines() if line.startswith("Usage:"))


def answer_help(args, doc):
    """With -h or --help first in args: prints doc and exits 0."""
    if args[:1] in (["-h"], ["--help"]):
        print(doc.strip())
        sys.exit(0)


def refuse(name, message, doc):
    """Ends the script with "<name>: <message>", the usage line and exit status 2."""
    print(f"{name}: {message}\n{usage_line(doc)}", file=sys.stderr)
    sys.exit(2)


def positional(args, name, doc, least, what):
    """args, which must hold no option and at least `least` arguments (what:
    what they are, for the message)."""
    bad = [a for a in args if a.startswith("-")]
    if bad:
        refuse(name, f"unknown option '{bad[0]}'", doc)
    if len(args) < least:
        refuse(name, f"expected {what}", doc)
    return args
