# Compares the trajectory of tests/cross/cross_master.c on another platform
# (second file) with the native linux64 one (first file), row by row.
#   awk -F, -v name=PLATFORM -v tolerance=1e-9 -f tests/cross/compare.awk NATIVE.csv OTHER.csv
# Prints "bit for bit" when every value prints the same (17 significant
# digits: the same double), else the largest differences in the pose
# (columns 2-7: m and rad), the velocity and the torque; exits 1 when the rows
# or headers differ or a pose differs by more than `tolerance`.
function fail(message) {
    print "cross: " name ": " message > "/dev/stderr"
    failed = 1
    exit 1
}
FNR == 1 {
    if (NR == 1) { header = $0 } else if ($0 != header) { fail("header differs") }
    next
}
NR == FNR { reference[FNR] = $0; rows = FNR; next }
{
    if (!(FNR in reference)) fail("more rows than the native run (" rows - 1 ")")
    last = FNR
    if ($0 == reference[FNR]) next
    split(reference[FNR], r, ",")
    if (NF != length(r) || $1 != r[1]) fail("row " FNR - 1 " is not at the same time")
    for (i = 2; i <= NF; i++) {
        if (($i "") == (r[i] "")) continue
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
    if (last != rows) fail("fewer rows than the native run (" last - 1 " of " rows - 1 ")")
    if (values == 0) {
        printf "cross: %s: %d points equal the native linux64 run bit for bit\n", name, rows - 1
        exit 0
    }
    printf "cross: %s: %d values differ from the native run: largest |difference| pose %.3g, " \
        "velocity %.3g, torque %.3g\n", name, values, pose, velocity, torque
    if (pose > tolerance) fail("pose differs by more than " tolerance)
}
