"""results.csv: one row per run, appended and flushed as each run ends, so that nothing done is
lost; read back for --resume; put in plan order (atomically) when the study completes. A new
study's rows go to a temporary file that replaces results.csv at its first row: until then (a
study refused, stopped or failed before any run ended) results.csv is as it was."""

import contextlib
import csv
import os
import tempfile


def cell(value):
    """A value as its CSV text: numbers exactly (repr), None as empty."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return repr(value)
    return str(value)


class Results:
    def __init__(self, path, columns):
        self.path = path
        self.columns = columns
        self._file = None
        self._pending = None  # a new study's file until its first row
        self.count = 0  # the rows in the file being written

    def read(self):
        """The rows already there, by run_id (a row cut short by a crash is dropped).
        @raises ValueError when the file's columns are not this plan's."""
        if not os.path.exists(self.path):
            return {}
        with open(self.path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None)
            if header is None:
                return {}
            if header != self.columns:
                raise ValueError(f"{self.path}: its columns are not this plan's (a different plan "
                                 "wrote it): use another --out, or remove it")
            rows = {}
            for fields in reader:
                if len(fields) == len(self.columns) and fields[0]:
                    rows[fields[0]] = fields
        return rows

    def open(self, keep=None):
        """Appends from here. `keep` (--resume): the rows to keep (complete ones), results.csv
        rewritten with them; None: a new study, in a temporary file until its first row."""
        if keep is not None:
            self._rewrite(list(keep.values()))
            self._file = open(self.path, "a", newline="")
        else:
            # named before it is made: a SIGINT at any point leaves close() its name to remove
            folder = os.path.dirname(os.path.abspath(self.path))
            self._pending = os.path.join(folder, f".results-{os.getpid()}.csv")
            self._file = open(self._pending, "w", newline="")
            csv.writer(self._file).writerow(self.columns)
        self._writer = csv.writer(self._file)
        self.count = len(keep or ())

    def append(self, row):
        fields = [cell(row.get(c)) for c in self.columns]
        self.count += 1  # first: a SIGINT mid-row still leaves close() a file to keep
        self._writer.writerow(fields)
        self._file.flush()
        os.fsync(self._file.fileno())
        self._settle()
        return fields

    def close(self):
        if self._file:
            self._file.close()
            self._file = None
        self._settle()

    def _settle(self):
        """The temporary file becomes results.csv once it has a row (the open file follows the
        rename); closed with none, it is dropped and results.csv is left as it was."""
        if self._pending and self.count:
            os.replace(self._pending, self.path)
        elif self._pending and self._file is None:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(self._pending)
        else:
            return
        self._pending = None

    def finish(self, order):
        """The rows in plan order (`order`: run ids), written to a temporary file then renamed."""
        rows = self.read()
        self._rewrite([rows[k] for k in order if k in rows])

    def _rewrite(self, rows):
        folder = os.path.dirname(os.path.abspath(self.path))
        fd, tmp = tempfile.mkstemp(dir=folder, prefix=".results-", suffix=".csv")
        try:
            with os.fdopen(fd, "w", newline="") as f:
                writer = csv.writer(f)
                writer.writerow(self.columns)
                writer.writerows(rows)
            os.replace(tmp, self.path)
        except BaseException:
            if os.path.exists(tmp):
                os.unlink(tmp)
            raise


def plot(path, rows, columns, x, y, series):
    """A scatter of column y over column x, one series per value of the `series` columns."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    for name in (x, y):
        if name not in columns:
            raise ValueError(f"plot: no column '{name}' in results.csv")
    ix, iy = columns.index(x), columns.index(y)
    groups = {}
    for fields in rows:
        try:
            px, py = float(fields[ix]), float(fields[iy])
        except ValueError:
            continue  # a failed run, or a column that is not a number
        label = ", ".join(fields[columns.index(s)] for s in series if fields[columns.index(s)])
        groups.setdefault(label, []).append((px, py))
    fig, ax = plt.subplots(figsize=(7, 4.5), dpi=110)
    for label, points in sorted(groups.items()):
        points.sort()
        ax.plot([p[0] for p in points], [p[1] for p in points], "o", ms=4, label=label or None)
    ax.set_xlabel(x)
    ax.set_ylabel(y)
    ax.set_title(f"{sum(len(p) for p in groups.values())} runs", fontsize=10)
    ax.grid(alpha=0.3)
    if any(groups):
        ax.legend(fontsize=8)
    fig.tight_layout()
    folder = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=folder, prefix=".plot-", suffix=".png")
    os.close(fd)
    fig.savefig(tmp)
    plt.close(fig)
    os.replace(tmp, path)
