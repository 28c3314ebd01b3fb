# Sourced by scripts/test.sh --sanitize and scripts/fuzz.sh: the sanitizers' options.
# Leaks in third-party libraries (fontconfig's caches, reached through cairo) are
# suppressed by scripts/lsan.supp; loci's own leaks are reported.
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:detect_stack_use_after_return=0:strict_string_checks=1"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
