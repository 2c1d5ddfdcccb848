# Compares a trajectory of tests/cross/cross_master.c on another platform
# (second file) with a reference run (first file: the native linux64 one, or
# the Rust master's CSV of the same columns), row by row.
#   awk -F, -v name=RUN -v reference=WHAT -v tolerance=1e-9 \
#       -f tests/cross/compare.awk REFERENCE.csv OTHER.csv
# Values are compared as numbers: both files print each double so that it
# reads back exactly (17 significant digits, or Rust's shortest round trip),
# so equal numbers are the same double (+0 and -0 aside): "bit for bit".
# Otherwise it prints the largest differences in the pose (columns 2-7: m and
# rad), the velocity and the torque; exits 1 when the rows or headers differ
# or a pose differs by more than `tolerance`; with tolerance=0, when any
# value of any column differs (the comparisons documented as bit for bit).
function fail(message) {
    print "cross: " name ": " message > "/dev/stderr"
    failed = 1
    exit 1
}
FNR == 1 {
    if (NR == 1) { header = $0 } else if ($0 != header) { fail("header differs") }
    next
}
NR == FNR { expected[FNR] = $0; rows = FNR; next }
{
    if (!(FNR in expected)) fail("more rows than the " reference " (" rows - 1 ")")
    last = FNR
    if ($0 == expected[FNR]) next
    split(expected[FNR], r, ",")
    if (NF != length(r) || $1 + 0 != r[1] + 0) fail("row " FNR - 1 " is not at the same time")
    for (i = 2; i <= NF; i++) {
        if ($i + 0 == r[i] + 0) continue
        values++
        d = $i - r[i]
        if (d < 0) d = -d
        if (i <= 7 && d > pose) pose = d
        else if (i > 7 && i <= 13 && d > velocity) velocity = d
        else if (i > 13 && d > torque) torque = d
    }
}
END {
    if (failed) exit 1
    if (last != rows) fail("fewer rows than the " reference " (" last - 1 " of " rows - 1 ")")
    if (values == 0) {
        printf "cross: %s: %d points equal the %s bit for bit\n", name, rows - 1, reference
        exit 0
    }
    printf "cross: %s: %d values differ from the %s: largest |difference| pose %.3g, " \
        "velocity %.3g, torque %.3g\n", name, values, reference, pose, velocity, torque
    if (tolerance == 0) fail("expected bit for bit")
    if (pose > tolerance) fail("pose differs by more than " tolerance)
}
