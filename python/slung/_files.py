"""Errors and the checks every reader makes before it opens a path."""
import contextlib
import os
import stat


class NotASlungFile(ValueError):
    """The path is not a Slung file or campaign: not HDF5, damaged, a directory
    or a special file, or HDF5 that Slung did not write. The message names the
    path and the reason (for a damaged object, which one)."""


_KINDS = ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO"), (stat.S_ISSOCK, "a socket"),
          (stat.S_ISCHR, "a character device"), (stat.S_ISBLK, "a block device"))


def kind(mode):
    """'a directory', 'a FIFO', … for a stat mode that is not a regular file."""
    return next((name for test, name in _KINDS if test(mode)), "not a regular file")


def check_regular_file(path, what):
    """Raises FileNotFoundError when `path` does not exist, NotASlungFile when it
    is not a regular file. Checked before opening: opening a FIFO blocks until a
    writer comes."""
    try:
        mode = os.stat(path).st_mode
    except FileNotFoundError:
        raise FileNotFoundError(f"'{path}' does not exist") from None
    except OSError as e:
        raise NotASlungFile(f"'{path}' is not {what}: it cannot be examined ({e.strerror})") from e
    if not stat.S_ISREG(mode):
        raise NotASlungFile(f"'{path}' is not {what}: it is {kind(mode)}, not a regular file")


def short(value, limit=60):
    """repr(value), cut to `limit` characters for a message."""
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."


@contextlib.contextmanager
def reading(path, what):
    """Turns any error raised while `what` is read from the open file `path`
    into NotASlungFile. h5py maps HDF5's errors onto OSError, RuntimeError,
    KeyError (a damaged object header), ValueError, TypeError…; once the file
    has opened, each of them means damaged or crafted content."""
    try:
        yield
    except NotASlungFile:
        raise
    except Exception as e:  # noqa: BLE001 - see the docstring
        raise NotASlungFile(f"'{path}' is damaged or was not written by Slung: {what} cannot be "
                            f"read ({type(e).__name__}: {e})") from e


def exit_on_bad_input(main):
    """Runs a script's `main()`. A path that does not exist (exit 66), or a file
    that is not what Slung writes (exit 65: NotASlungFile, a missing group or
    dataset), ends it with one line naming it instead of a traceback, as the
    `slung` commands exit."""
    import sys

    script = os.path.basename(sys.argv[0])
    try:
        main()
    except FileNotFoundError as e:
        print(f"{script}: error: {e}", file=sys.stderr)
        sys.exit(66)
    except (NotASlungFile, KeyError) as e:
        print(f"{script}: error: {e.args[0] if isinstance(e, KeyError) and e.args else e}",
              file=sys.stderr)
        sys.exit(65)
