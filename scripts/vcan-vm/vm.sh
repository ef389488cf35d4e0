#!/usr/bin/env bash
# A small Linux VM with SocketCAN, for the tests this machine's kernel cannot run (it has no
# AF_CAN). Built once from Debian packages only — the bookworm kernel (apt-get download, dpkg -x),
# busybox-static, qemu-system-x86 — into a cache, then:
#   scripts/vcan-vm/vm.sh run COMMAND [ARGS…]   runs COMMAND in the VM (in the current folder) with
#                                               vcan0 up and the host's root mounted read-only over
#                                               9p under a tmpfs overlay; exits with its status
#   scripts/vcan-vm/vm.sh build                 just builds the cache
# Exit 77 (skip) when QEMU, busybox or the kernel package is unavailable, with the reason.
# HIL_VCAN_CACHE: the cache folder (default ~/.cache/hilbench/vcan-vm). HIL_VCAN_TIMEOUT: s.
# The guest's writes (e.g. to /tmp) land in the tmpfs overlay and vanish with the VM.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
# One cache per version of this script and the init: a change rebuilds it.
cache=${HIL_VCAN_CACHE:-${HOME:-/root}/.cache/hilbench/vcan-vm}/$(cat "$here/vm.sh" "$here/init" | sha256sum | cut -c1-12)
skip() { echo "SKIP: $*" >&2; exit 77; }

build() {
  mkdir -p "$(dirname "$cache")"
  exec 9>"$cache.lock"
  flock 9  # tests running in parallel build the cache once
  [ -s "$cache/vmlinux" ] && [ -s "$cache/initramfs.cpio" ] && return 0
  command -v qemu-system-x86_64 >/dev/null || skip "qemu-system-x86_64 not found (apt-get install qemu-system-x86)"
  [ -x /bin/busybox ] || skip "busybox not found (apt-get install busybox-static)"
  file /bin/busybox 2>/dev/null | grep -q 'statically linked' || skip "/bin/busybox is not static (apt-get install busybox-static)"
  local work pkg ver kernel
  work=$(mktemp -d)
  trap 'rm -rf "$work"' RETURN
  pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/ {print $2; exit}')
  if [ -z "$pkg" ] && [ "$(id -u)" -eq 0 ]; then  # empty package lists on a fresh machine
    apt-get update -q >/dev/null 2>&1 || true
    pkg=$(apt-cache depends linux-image-amd64 2>/dev/null | awk '/Depends: linux-image-[0-9]/ {print $2; exit}')
  fi
  [ -n "$pkg" ] || skip "no linux-image-amd64 in the package lists (run apt-get update)"
  if ! (cd "$work" && apt-get download "$pkg" >/dev/null 2>&1); then
    [ "$(id -u)" -eq 0 ] && apt-get update -q >/dev/null 2>&1 || true  # lists older than the mirror
    (cd "$work" && apt-get download "$pkg" >/dev/null 2>&1) || skip "apt-get download $pkg failed (no network?)"
  fi
  dpkg -x "$work"/*.deb "$work/x"
  ver=${pkg#linux-image-}
  kernel="$work/x/boot/vmlinuz-$ver"
  # Boot the uncompressed vmlinux (PVH): decompressing a bzImage under TCG costs seconds.
  local off
  off=$(LC_ALL=C grep -obUaP '\xfd7zXZ\x00' "$kernel" | head -1 | cut -d: -f1 || true)
  [ -n "$off" ] || skip "no XZ payload in $kernel"
  mkdir -p "$cache"
  tail -c +$((off + 1)) "$kernel" | xz -dc --single-stream > "$cache/vmlinux" 2>/dev/null || true
  [ -s "$cache/vmlinux" ] || skip "could not extract vmlinux from $kernel"
  local root="$work/initramfs" mods="$work/x/lib/modules/$ver/kernel"
  mkdir -p "$root"/{bin,modules,proc,sys,dev,lower,rw,newroot}
  cp /bin/busybox "$root/bin/busybox"
  # Load order: the .deb has no modules.dep; each needs only those before it.
  for m in can can-raw can-dev vcan virtio_ring virtio virtio_pci_legacy_dev virtio_pci_modern_dev virtio_pci \
           netfs fscache 9pnet 9pnet_virtio 9p overlay; do
    f=$(find "$mods" -name "$m.ko*" | head -1)
    [ -n "$f" ] || skip "module $m missing from $pkg"
    cp "$f" "$root/modules/"
    echo "${f##*/}" >> "$root/modules/order"
  done
  cp "$here/init" "$root/init"
  chmod +x "$root/init"
  (cd "$root" && find . | /bin/busybox cpio -o -H newc 2>/dev/null) > "$cache/initramfs.cpio"
  echo "$pkg" > "$cache/kernel-version"
}

run() {
  build
  local io status
  io=$(mktemp -d)
  trap 'rm -rf "$io"' RETURN
  { printf 'cd %q\n' "$PWD"; printf '%q ' "$@"; echo; } > "$io/cmd.sh"
  set +e
  timeout "${HIL_VCAN_TIMEOUT:-900}" qemu-system-x86_64 -machine pc -cpu qemu64 -smp 1 -m 1024M -nographic -no-reboot \
    -kernel "$cache/vmlinux" -initrd "$cache/initramfs.cpio" -append 'console=ttyS0 quiet panic=-1' \
    -device isa-debug-exit,iobase=0xf4,iosize=0x04 \
    -virtfs local,path=/,mount_tag=hostroot,security_model=none,readonly=on,multidevs=remap \
    -virtfs local,path="$io",mount_tag=io,security_model=none,multidevs=remap \
    > "$io/console.log" 2>&1
  status=$?
  set -e
  cat "$io/out.log" 2>/dev/null || true
  # isa-debug-exit: QEMU exits with (status << 1) | 1; an even status means the guest never said.
  if [ $((status & 1)) -eq 1 ] && [ -f "$io/done" ]; then
    status=$((status >> 1))
    if [ "$status" -ne 0 ] && [ "$status" -ne 77 ]; then
      echo "vcan VM: the command exited with $status; console:" >&2
      cat "$io/console.log" >&2
    fi
    return "$status"
  fi
  echo "vcan VM: no result (qemu exit $status); console:" >&2
  cat "$io/console.log" >&2
  return 3
}

case "${1:-}" in
  build) build; echo "vcan VM cache: $cache ($(cat "$cache/kernel-version"))" ;;
  run) shift; [ $# -gt 0 ] || { echo "usage: vm.sh run COMMAND [ARGS…]" >&2; exit 2; }; run "$@" ;;
  *) echo "usage: vm.sh build | run COMMAND [ARGS…]" >&2; exit 2 ;;
esac
