# Sourced by the QEMU test scripts: skip (exit 77, with the reason) when qemu-system-arm or the
# ELF `$1` is missing, and give the script a work folder removed at exit ($work).
require_qemu_and() {
  command -v qemu-system-arm >/dev/null 2>&1 || { echo "SKIP: qemu-system-arm not found (scripts/setup.sh installs it)"; exit 77; }
  [ -f "$1" ] || { echo "SKIP: $1 not built (arm-none-eabi-g++ missing when the build was configured)"; exit 77; }
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
}
