"""The one exception type for bad input anywhere: its message is shown to the user as is (no traceback)."""


class InputError(ValueError):
    """A request, argument or file the project cannot use; str(e) says what is wrong in one line."""
