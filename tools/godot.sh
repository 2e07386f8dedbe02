#!/usr/bin/env bash
# Ultraversal's Godot launcher.
#
# Finds a Godot >= 4.6 and runs it with the given arguments:
#   1. $GODOT, if set;
#   2. `godot` (or `godot4`) on PATH, if it reports version 4.6 or newer;
#   3. otherwise, on Debian-like Linux, a private copy of Debian's `godot`
#      package (from testing, falling back to unstable), unpacked once into
#      .cache/godot/ and reused. Nothing is installed into the system.
#      That copy needs a newer C library than the system's, so it runs on the
#      copy's own loader: a copy of its binary, usr/bin/godot-patched, made
#      once with Debian's `patchelf` (fetched the same private way when the
#      system has none), names that loader as its ELF interpreter and the
#      copy's library folders as its search path, and runs with those folders
#      in LD_LIBRARY_PATH too (libraries with their own search path, such as
#      libpulse, need it), set for Godot only. Ahead of them in that variable
#      comes a folder of links to the system's own C library, so a system
#      program that Godot starts (`sh`, or the game's OS.execute) still loads
#      the C library it was built for. Such a Godot is its own executable, so
#      its editor can run the game (F5/F6). If the copy cannot be made, Godot
#      starts through the loader directly (the editor then cannot run the game).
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
# The real path (the cache may be a link shared by several checkouts): the
# patched Godot names its loader by it.
[ -d "$cache" ] && cache="$(cd "$cache" && pwd -P)"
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

loader="$prefix/usr/lib/x86_64-linux-gnu/ld-linux-x86-64.so.2"
libs="$prefix/usr/lib/x86_64-linux-gnu:$prefix/usr/lib/x86_64-linux-gnu/pulseaudio:$prefix/usr/lib"
patched="$prefix/usr/bin/godot-patched"
# Links to the system's C library (see above), searched before $libs.
system_libc="$cache/godot/system-libc"
# The fallback: the unpacked binary started by the copy's loader.
loader_cmd=("$loader" --library-path "$libs" "$prefix/usr/bin/godot")
patched_cmd=(env "LD_LIBRARY_PATH=$system_libc:$libs${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$patched")
# The C library's own files (glibc's sonames), as Debian's libc6 ships them.
GLIBC_SONAMES=(libc.so.6 libm.so.6 libmvec.so.1 libpthread.so.0 libdl.so.2 librt.so.1 libresolv.so.2
	libanl.so.1 libutil.so.1 libnsl.so.1 libnss_compat.so.2 libnss_dns.so.2 libnss_files.so.2
	libnss_hesiod.so.2 libBrokenLocale.so.1 libc_malloc_debug.so.0 libthread_db.so.1)

GFX_PACKAGES=(libgl1-mesa-dri libegl1 libgl1 libglx-mesa0 libegl-mesa0 mesa-vulkan-drivers libvulkan1 libgles2)

apt_dir="$cache/godot/apt"
apt_opts=()

private_apt() {
	# Writes the private apt configuration (Debian testing, sid as fallback;
	# its own lists, cache and an empty status) into $apt_dir and sets apt_opts.
	command -v apt-get >/dev/null || { log "no Godot >= 4.6 found and no apt-get to fetch one; set GODOT=/path/to/godot"; exit 1; }
	[ "$(uname -m)" = x86_64 ] || { log "automatic download supports x86_64 only; set GODOT=/path/to/godot"; exit 1; }
	mkdir -p "$apt_dir/sources" "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$prefix"
	local keyring=/usr/share/keyrings/debian-archive-keyring.gpg
	[ -f "$keyring" ] || { log "missing $keyring (package debian-archive-keyring)"; exit 1; }
	cat >"$apt_dir/sources/ultraversal.sources" <<SRC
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
	[ -f "$apt_dir/status" ] || : >"$apt_dir/status"
	apt_opts=(-o Dir::Etc::SourceList=/dev/null -o "Dir::Etc::SourceParts=$apt_dir/sources"
		-o "Dir::State::Lists=$apt_dir/lists" -o "Dir::State::status=$apt_dir/status"
		-o "Dir::Cache=$apt_dir/cache" -o APT::Install-Recommends=false
		-o Debug::NoLocking=1 -o APT::Default-Release=forky -qq)
}

fetch_debian() {
	# fetch_debian <marker> <packages...>: download the closure of the packages
	# from Debian testing (sid as fallback) with a private apt state and unpack
	# every .deb into $prefix.
	local marker="$1"
	shift
	[ -f "$prefix/.$marker" ] && return 0
	private_apt
	log "fetching $* from Debian testing/unstable into $prefix (once)"
	apt-get "${apt_opts[@]}" update >&2
	if ! apt-get "${apt_opts[@]}" -y --download-only install "$@" >&2; then
		log "testing failed; trying unstable"
		apt-get "${apt_opts[@]}" -o APT::Default-Release=sid -y --download-only install "$@" >&2
	fi
	local deb
	for deb in "$apt_dir/cache/archives/"*.deb; do
		dpkg-deb -x "$deb" "$prefix"
	done
	rm -f "$apt_dir/cache/archives/"*.deb
	touch "$prefix/.$marker"
}

patchelf_cmd=()

find_patchelf() {
	# Sets patchelf_cmd: the system's patchelf, or Debian's package alone
	# (its libraries are the copy's own) unpacked into $cache/godot/patchelf
	# and run through the copy's loader.
	if command -v patchelf >/dev/null; then
		patchelf_cmd=("$(command -v patchelf)")
		return 0
	fi
	local dir="$cache/godot/patchelf"
	if [ ! -x "$dir/usr/bin/patchelf" ]; then
		private_apt
		local work="$dir.tmp.$$"
		rm -rf "$work" && mkdir -p "$work/debs"
		log "fetching patchelf from Debian testing into $dir (once)"
		if { (cd "$work/debs" && apt-get "${apt_opts[@]}" download patchelf) >&2 2>/dev/null ||
			{ apt-get "${apt_opts[@]}" update >&2 &&
				(cd "$work/debs" && apt-get "${apt_opts[@]}" download patchelf) >&2; }; } &&
			dpkg-deb -x "$work/debs/"patchelf_*.deb "$work/root" &&
			[ -x "$work/root/usr/bin/patchelf" ]; then
			rm -rf "$dir" && mv "$work/root" "$dir"
		fi
		rm -rf "$work"
		[ -x "$dir/usr/bin/patchelf" ] || return 1
	fi
	patchelf_cmd=("$loader" --library-path "$libs" "$dir/usr/bin/patchelf")
}

link_system_libc() {
	# Makes $system_libc once: links to the system's glibc files, found next to
	# its loader (none on a system without one: the folder is then empty).
	[ -d "$system_libc" ] && return 0
	local tmp="$system_libc.tmp.$$" dir name
	mkdir -p "$tmp"
	for dir in /lib/x86_64-linux-gnu /usr/lib/x86_64-linux-gnu /lib64 /usr/lib64; do
		[ -e "$dir/libc.so.6" ] || continue
		for name in "${GLIBC_SONAMES[@]}"; do
			[ -e "$dir/$name" ] && ln -s "$dir/$name" "$tmp/$name"
		done
		break
	done
	mv "$tmp" "$system_libc" 2>/dev/null || rm -rf "$tmp"
}

patch_godot() {
	# True when $patched runs: made once (and again when the cache moved) from a
	# copy of usr/bin/godot, swapped in by a rename so Godots already running
	# from it are not disturbed.
	local stamp="$patched.interpreter" want="$loader rpath=$libs"
	link_system_libc
	if [ -x "$patched" ] && [ "$(cat "$stamp" 2>/dev/null)" = "$want" ]; then
		return 0
	fi
	# A failed attempt is not repeated on every start (remove the file to try again).
	[ "$(cat "$patched.failed" 2>/dev/null)" = "$want" ] && return 1
	find_patchelf || { echo "$want" >"$patched.failed"; return 1; }
	local tmp="$patched.tmp.$$"
	if cp "$prefix/usr/bin/godot" "$tmp" &&
		"${patchelf_cmd[@]}" --set-interpreter "$loader" --force-rpath --set-rpath "$libs" "$tmp" >&2 &&
		version_ok env "LD_LIBRARY_PATH=$system_libc:$libs" "$tmp"; then
		mv -f "$tmp" "$patched"
		echo "$want" >"$stamp.tmp.$$" && mv -f "$stamp.tmp.$$" "$stamp"
		rm -f "$patched.failed"
		log "made $patched (its interpreter is the copy's loader)"
		return 0
	fi
	rm -f "$tmp"
	echo "$want" >"$patched.failed"
	return 1
}

private_godot() {
	# Sets godot_cmd to the private copy: the patched binary, else the loader.
	private=1
	if patch_godot; then
		godot_cmd=("${patched_cmd[@]}")
	else
		log "no $patched (patchelf failed; to retry, remove $patched.failed): starting Godot through its loader, so the editor cannot run the game (F5/F6)"
		godot_cmd=("${loader_cmd[@]}")
	fi
}

godot_cmd=()
private=0
if [ -n "${GODOT:-}" ]; then
	godot_cmd=("$GODOT")
elif [ -f "$prefix/.godot" ]; then
	private_godot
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
	version_ok "${loader_cmd[@]}" || { log "the downloaded Godot does not run"; exit 1; }
	private_godot
fi

if [ "$gfx" -eq 1 ]; then
	if [ "$private" -eq 1 ]; then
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
