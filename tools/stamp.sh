# stamp.sh - the stamp of a file a tool writes with measured figures: the
# commit the tree was built at and the machine. Sourced by
# tools/results_table.sh (make bench, bench-boards, size) and
# tools/figures.sh (timing.md).

# The commit, "-dirty" when the tree had changes.
stamp_commit() { git describe --always --dirty 2>/dev/null || echo "no git"; }

# "x86_64 (CPU model, N cores)".
stamp_machine() {
    stamp_cpu=$(sed -n 's/^model name[[:space:]]*: //p' /proc/cpuinfo 2>/dev/null | head -n 1)
    echo "$(uname -m) (${stamp_cpu:-CPU model unknown}, $(getconf _NPROCESSORS_ONLN 2>/dev/null || echo "?") cores)"
}
