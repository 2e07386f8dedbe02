#!/usr/bin/env bash
# Ultraversal's Godot launcher.
#
# Finds a Godot >= 4.6 and runs it with the given arguments:
#   1. $GODOT, if set;
#   2. `godot` (or `godot4`) on PATH, if it reports version 4.6 or newer;
#   3. otherwise, on Debian-like Linux, a private copy of Debian's `godot`
#      package (from testing, falling back to unstable), unpacked once into
#      .cache/godot/ and reused. Nothing is installed into the system.
#
# Options (before Godot's own arguments):
#   --gfx       also fetch Mesa's software OpenGL/Vulkan drivers into the
#               private copy and run under Xvfb (for screenshots headless)
#   --fixed     add `--fixed-fps 60` (deterministic physics, no real-time sync)
#   --bootstrap only make sure Godot is available; print its path
#   --version   print the version of the Godot that would be used
#
# Environment: GODOT (explicit binary), ULTRAVERSAL_CACHE (cache folder,
# default <project>/.cache).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cache="${ULTRAVERSAL_CACHE:-$here/.cache}"
prefix="$cache/godot/prefix"
gfx=0
fixed=0
bootstrap_only=0
while [ $# -gt 0 ]; do
	case "$1" in
	--gfx) gfx=1; shift ;;
	--fixed) fixed=1; shift ;;
	--bootstrap) bootstrap_only=1; shift ;;
	*) break ;;
	esac
done

log() { echo "[godot.sh] $*" >&2; }

version_ok() {
	# True when "$1 --version" prints 4.6 or newer.
	local v major minor
	v="$("$@" --version 2>/dev/null | head -n 1)" || return 1
	major="${v%%.*}"
	minor="${v#*.}"
	minor="${minor%%.*}"
	[[ "$major" =~ ^[0-9]+$ && "$minor" =~ ^[0-9]+$ ]] || return 1
	[ "$major" -gt 4 ] || { [ "$major" -eq 4 ] && [ "$minor" -ge 6 ]; }
}

private_cmd=("$prefix/usr/lib/x86_64-linux-gnu/ld-linux-x86-64.so.2"
	--library-path "$prefix/usr/lib/x86_64-linux-gnu:$prefix/usr/lib/x86_64-linux-gnu/pulseaudio:$prefix/usr/lib"
	"$prefix/usr/bin/godot")

GFX_PACKAGES=(libgl1-mesa-dri libegl1 libgl1 libglx-mesa0 libegl-mesa0 mesa-vulkan-drivers libvulkan1 libgles2)

fetch_debian() {
	# fetch_debian <marker> <packages...>: download the closure of the packages
	# from Debian testing (sid as fallback) with a private apt state and unpack
	# every .deb into $prefix.
	local marker="$1"
	shift
	[ -f "$prefix/.$marker" ] && return 0
	command -v apt-get >/dev/null || { log "no Godot >= 4.6 found and no apt-get to fetch one; set GODOT=/path/to/godot"; exit 1; }
	[ "$(uname -m)" = x86_64 ] || { log "automatic download supports x86_64 only; set GODOT=/path/to/godot"; exit 1; }
	local apt="$cache/godot/apt"
	mkdir -p "$apt/sources" "$apt/lists/partial" "$apt/cache/archives/partial" "$prefix"
	local keyring=/usr/share/keyrings/debian-archive-keyring.gpg
	[ -f "$keyring" ] || { log "missing $keyring (package debian-archive-keyring)"; exit 1; }
	cat >"$apt/sources/ultraversal.sources" <<SRC
Types: deb
URIs: http://deb.debian.org/debian
Suites: forky
Components: main
Signed-By: $keyring

Types: deb
URIs: http://deb.debian.org/debian
Suites: sid
Components: main
Signed-By: $keyring
SRC
	: >"$apt/status"
	local opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$apt/sources"
		-o "Dir::State::Lists=$apt/lists" -o "Dir::State::status=$apt/status"
		-o "Dir::Cache=$apt/cache" -o APT::Install-Recommends=false
		-o Debug::NoLocking=1 -o APT::Default-Release=forky -qq)
	log "fetching $* from Debian testing/unstable into $prefix (once)"
	apt-get "${opts[@]}" update >&2
	if ! apt-get "${opts[@]}" -y --download-only install "$@" >&2; then
		log "testing failed; trying unstable"
		apt-get "${opts[@]}" -o APT::Default-Release=sid -y --download-only install "$@" >&2
	fi
	local deb
	for deb in "$apt/cache/archives/"*.deb; do
		dpkg-deb -x "$deb" "$prefix"
	done
	rm -f "$apt/cache/archives/"*.deb
	touch "$prefix/.$marker"
}

godot_cmd=()
if [ -n "${GODOT:-}" ]; then
	godot_cmd=("$GODOT")
elif [ -f "$prefix/.godot" ]; then
	godot_cmd=("${private_cmd[@]}")
else
	for candidate in godot godot4; do
		if command -v "$candidate" >/dev/null && version_ok "$candidate"; then
			godot_cmd=("$(command -v "$candidate")")
			break
		fi
	done
fi
if [ ${#godot_cmd[@]} -eq 0 ]; then
	fetch_debian godot godot
	godot_cmd=("${private_cmd[@]}")
	version_ok "${godot_cmd[@]}" || { log "the downloaded Godot does not run"; exit 1; }
fi

if [ "$gfx" -eq 1 ]; then
	if [ "${godot_cmd[0]}" = "${private_cmd[0]}" ]; then
		fetch_debian gfx "${GFX_PACKAGES[@]}"
		export LIBGL_DRIVERS_PATH="$prefix/usr/lib/x86_64-linux-gnu/dri"
		export __EGL_VENDOR_LIBRARY_DIRS="$prefix/usr/share/glvnd/egl_vendor.d"
		export VK_ICD_FILENAMES="$prefix/usr/share/vulkan/icd.d/lvp_icd.json"
	fi
	if [ -z "${DISPLAY:-}" ]; then
		if ! command -v xvfb-run >/dev/null; then
			if [ "$(id -u)" -eq 0 ] && command -v apt-get >/dev/null; then
				log "installing xvfb from the system's Debian release"
				DEBIAN_FRONTEND=noninteractive apt-get -qq update >&2 || true
				DEBIAN_FRONTEND=noninteractive apt-get -qq -y install xvfb xauth >&2
			else
				log "no display and no xvfb-run; install xvfb (e.g. sudo apt-get install xvfb)"
				exit 1
			fi
		fi
		godot_cmd=(xvfb-run -a -s "-screen 0 1280x720x24" "${godot_cmd[@]}")
	fi
fi

if [ "$bootstrap_only" -eq 1 ]; then
	printf '%s\n' "${godot_cmd[@]}"
	exit 0
fi
extra=()
[ "$fixed" -eq 1 ] && extra+=(--fixed-fps 60)
[ "$gfx" -eq 1 ] && extra+=(--audio-driver Dummy)
exec "${godot_cmd[@]}" "${extra[@]}" "$@"
