"""Errors of the analysis tools: bad input maps to exit code 2."""


class InputError(Exception):
    """Bad input: names the file, where in it (JSON pointer, CSV column or line) and what was expected."""

    def __init__(self, file, where, message):
        self.file = str(file)
        self.where = where or "/"
        self.message = message
        super().__init__(f"{self.file}: {self.where}: {self.message}")


def run_main(main, argv=None):
    """Runs main(argv) and turns InputError into a message on stderr and exit code 2."""
    import sys

    try:
        return main(argv)
    except InputError as e:
        print(str(e), file=sys.stderr)
        return 2
    except BrokenPipeError:
        return 0
