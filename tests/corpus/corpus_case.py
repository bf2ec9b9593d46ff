"""One case of the bad-input corpus."""

import os


class Case:
    """`make(world, folder)` writes the case's inputs into `folder` and returns the
    command's arguments; `needle` is a regular expression the one stderr line must match.
    `root_only` cases (a tmpfs) are skipped for other users; `cleanup(folder)` runs
    after the case whatever its result."""

    def __init__(self, name, make, needle, root_only=False, cleanup=None, env=None,
                 may_change="", post_check=None, skip_reason="", valid=False):
        """`valid`: the input is good (if degenerate) data: the command must exit 0, with
        nothing but warnings on stderr, `needle` matching its stdout or stderr, and may
        write its outputs.
        `may_change`: a path prefix (relative to the case folder) whose files the command
        may change (a database that took some trials before the disk filled);
        `post_check(folder)` returns "" or what is wrong afterwards."""
        self.skip_reason = skip_reason
        self.valid = valid
        self.may_change = may_change
        self.post_check = post_check
        self.name = name
        self.make = make
        self.needle = needle
        self.root_only = root_only
        self.cleanup = cleanup
        self.env = env

    def skip(self):
        if self.skip_reason:
            return self.skip_reason
        if self.root_only and os.geteuid() != 0:
            return "needs root for a small tmpfs (mount -t tmpfs); not run as root"
        return ""


def text_file(folder, name, text, mode="w"):
    path = os.path.join(folder, name)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, mode) as f:
        f.write(text)
    return path


def set_field(row, col, value, sep):
    """A change of text lines: field `col` of line `row` (split at `sep`) set to `value`;
    returns the whole text."""
    def f(lines):
        cells = lines[row].split(sep)
        cells[col] = value
        lines[row] = sep.join(cells)
        return "\n".join(lines)
    return f
