#!/usr/bin/env python3
"""Compares two CSV files of numbers with the same header and shape: prints the largest
difference of any entry relative to the largest magnitude in the file's columns after the first
(the time, or an index: a column such as energy.csv's balance error is itself round-off of the
others, so each column is measured against the file's scale), and exits 1 when that exceeds
TOLERANCE (2 when the files differ in shape or header). Usage:
  compare_csv.py A B TOLERANCE
"""

import csv
import sys


def main():
    if len(sys.argv) != 4:
        sys.exit("usage: compare_csv.py A B TOLERANCE")
    with open(sys.argv[1]) as a, open(sys.argv[2]) as b:
        rows_a, rows_b = list(csv.reader(a)), list(csv.reader(b))
    tolerance = float(sys.argv[3])
    if len(rows_a) != len(rows_b) or not rows_a or rows_a[0] != rows_b[0]:
        print(f"{sys.argv[1]} and {sys.argv[2]} differ in header or number of rows")
        sys.exit(2)
    columns = len(rows_a[0])
    scale = max((abs(float(value)) for row in rows_a[1:] for value in row[1:]), default=0.0)
    worst, where = 0.0, ""
    for r, (row_a, row_b) in enumerate(zip(rows_a[1:], rows_b[1:]), start=2):
        if len(row_a) != columns or len(row_b) != columns:
            print(f"row {r} has another number of columns")
            sys.exit(2)
        for c in range(columns):
            difference = abs(float(row_a[c]) - float(row_b[c])) / max(scale, 1e-300)
            if difference > worst:
                worst, where = difference, f"row {r}, column {rows_a[0][c]}"
    print(f"{worst:.3g}" + (f" ({where})" if where else ""))
    sys.exit(1 if worst > tolerance else 0)


if __name__ == "__main__":
    main()
