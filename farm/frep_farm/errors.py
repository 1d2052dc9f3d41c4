"""The farm's failures and their exit codes (docs/farm.md)."""

EXIT_FAILURE = 1  # a model that does not compile, an unwritable output, a failed task
EXIT_USAGE = 2  # a malformed command line
EXIT_CLUSTER = 3  # the scheduler cannot be reached


class FarmError(Exception):
    """A failure the user should see; str() is the complete message."""

    def __init__(self, message, code=EXIT_FAILURE):
        super().__init__(message)
        self.code = code
