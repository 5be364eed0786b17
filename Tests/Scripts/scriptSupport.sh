# Sourced by the test scripts that take MCSDA CONFIG_DIR WORK_DIR: sets MCSDA, CONFIG and WORK,
# makes WORK a fresh folder and the current one, and defines fail and expect.

MCSDA="$1"
CONFIG="$2"
WORK="$3"
fail() { echo "FAILED: $*" >&2; exit 1; }

# expect EXIT-CODE MESSAGE-PATTERN COMMAND...: the command exits with the code and says the pattern on stderr.
expect()
{
  local code="$1" pattern="$2"
  shift 2
  set +e
  "$@" > out.txt 2> err.txt
  local got=$?
  set -e
  [ "$got" = "$code" ] || fail "'$*' exited with $got, not $code: $(cat err.txt)"
  grep -q -- "$pattern" err.txt || fail "'$*' said '$(cat err.txt)', not '$pattern'"
}

rm -rf "$WORK"
mkdir -p "$WORK"
cd "$WORK"
