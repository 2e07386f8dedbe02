#!/usr/bin/env python3
"""Builds Ultraversal's two Asset Library downloads and their listings (`make package`).

Writes into out/package/:
  ultraversal-addon-<version>.zip    for a game developer: addons/ultraversal/ only, with the
                                     ready parkour player under addons/ultraversal/parkour/
  ultraversal-project-<version>.zip  for a learner: the whole project as a template
  ultraversal-addon-<version>.md/.json, ultraversal-project-<version>.md/.json
                                     the listings (docs/asset_library/), version and URLs stamped

<version> is `version=` of addons/ultraversal/plugin.cfg. Each zip holds one top folder
(`ultraversal-addon-<version>/`), as the repository archives the Asset Library serves do; the
editor's installer strips it.

How the addon carries the player (docs/PACKAGING.md tells the whole design):
the repository keeps the player at the top level (states/, drivers/, scenes/player/,
scenes/mannequin/), where the template and the tutorials use it. The addon download copies
those folders whole -- whatever states, abilities, presets and collider sets they hold, no file
list -- plus any file outside them that they reference, to the same relative paths under
addons/ultraversal/parkour/, and rewrites every `res://` path to a moved file in every text file
of the download (the framework's too: the replay dock's default preview model). Nothing else
changes: class names are the repository's (the player's are all `Parkour*`), the `.uid` files
travel with their scripts, so every uid stays unique in a project that has only the addon.
The build refuses to write a download in which a `res://` path does not resolve inside it, in
which two scripts declare one class name, or which holds anything outside addons/ultraversal/.

Both downloads are built from the working tree's files that git tracks or would track
(`git ls-files --cached --others --exclude-standard`); the project template drops what
.gitattributes marks `export-ignore`, so a clean checkout's `git archive HEAD` (what the Asset
Library serves for the template's listing) holds exactly the template's files. The addon's
listing points at a commit of the `asset-library` branch whose tree is the addon download
(`--branch` writes that commit; `make asset-library-branch`).

Usage: package.py [--out DIR] [--repository URL] [--branch NAME] [--list] [--manifest]

--manifest prints, without writing anything, one JSON object: "addon" maps every file of the addon
download to the repository file it is made from (the relocation map), "project" lists the
template's files. The docs check (tests/docs/) reads it.
"""
from __future__ import annotations

import argparse
import json
import os
import re
import subprocess
import sys
import zipfile
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
ADDON = "addons/ultraversal"
# Where the addon download puts the player's files (the repository's top level, relocated).
KIT = ADDON + "/parkour"
# The player's folders, copied whole (other files they reference are added by the closure).
PLAYER_ROOTS = ("states", "drivers", "scenes/player", "scenes/mannequin")
PLAYER_SCENE = "scenes/player/player.tscn"
# Files of the repository's docs shipped inside the addon (source -> path in the download).
ADDON_DOCS = {"docs/USING.md": ADDON + "/USING.md", "CHANGELOG.md": ADDON + "/CHANGELOG.md"}
LISTINGS = ROOT / "docs" / "asset_library"
TEXT_SUFFIXES = {
    ".gd", ".tscn", ".tres", ".cfg", ".md", ".gdshader", ".import", ".json", ".txt", ".uid",
    ".svg", ".gdignore",
}
# A res:// path as it appears in code, scenes, resources and docs.
RES_PATH = re.compile(r"res://[A-Za-z0-9_./%-]*")
CLASS_NAME = re.compile(r"^class_name\s+(\w+)", re.MULTILINE)
DEFAULT_REPOSITORY = "https://github.com/OWNER/ultraversal"
# Fixed time stamp for every zip entry: the same files give the same zip.
ZIP_TIME = (2026, 1, 1, 0, 0, 0)


class PackageError(Exception):
    """A download that would not work where the installer puts it."""


@dataclass
class Download:
    """One zip: its name and its files (path inside the project -> bytes)."""

    name: str
    files: dict[str, bytes] = field(default_factory=dict)


def git(*args: str, stdin: bytes | None = None, env: dict[str, str] | None = None) -> bytes:
    """Runs git in the repository and returns its standard output."""
    return subprocess.run(
        ["git", *args], cwd=ROOT, input=stdin, check=True, capture_output=True, env=env
    ).stdout


def project_files() -> list[str]:
    """Files git tracks or would track in the working tree (deleted ones left out)."""
    names = git("ls-files", "-z", "--cached", "--others", "--exclude-standard").split(b"\0")
    paths = sorted({n.decode() for n in names if n})
    return [p for p in paths if (ROOT / p).is_file()]


def export_ignored(paths: list[str]) -> set[str]:
    """The paths that .gitattributes marks `export-ignore`, themselves or by a parent folder."""
    candidates: set[str] = set()
    for path in paths:
        parts = path.split("/")
        candidates.update("/".join(parts[: i + 1]) for i in range(len(parts)))
    ordered = sorted(candidates)
    out = git("check-attr", "-z", "--stdin", "export-ignore", stdin="\0".join(ordered).encode())
    fields = out.split(b"\0")
    ignored_prefixes = {
        fields[i].decode() for i in range(0, len(fields) - 2, 3) if fields[i + 2] == b"set"
    }
    result = set()
    for path in paths:
        parts = path.split("/")
        if any("/".join(parts[: i + 1]) in ignored_prefixes for i in range(len(parts))):
            result.add(path)
    return result


def version() -> str:
    """`version=` of the plugin's plugin.cfg."""
    text = (ROOT / ADDON / "plugin.cfg").read_text(encoding="utf-8")
    found = re.search(r'^version="([^"]+)"', text, re.MULTILINE)
    if not found:
        raise PackageError(f"{ADDON}/plugin.cfg has no version=\"…\"")
    return found.group(1)


def is_text(path: str) -> bool:
    """Whether a file is text whose res:// paths are read and rewritten."""
    return Path(path).suffix in TEXT_SUFFIXES or path.endswith(".gdignore")


def references(data: bytes) -> set[str]:
    """The res:// paths a text file names (format strings such as `res://x/%s.tres` included)."""
    return {m.group(0).rstrip(".") for m in RES_PATH.finditer(data.decode("utf-8", "replace"))}


def resolves(ref: str, files: set[str], folders: set[str]) -> bool:
    """Whether a res:// path names a file or folder of the download (or a pattern in one)."""
    path = ref[len("res://") :]
    if path.startswith(".godot/"):
        return True  # an import's cache file, written by the user's editor
    if "%" in path:
        path = path[: path.index("%")]
        return any(f.startswith(path) for f in files)
    return path in files or path.rstrip("/") in folders or path == ""


def folders_of(files: set[str]) -> set[str]:
    """Every folder that holds one of the files."""
    result = set()
    for path in files:
        parts = path.split("/")[:-1]
        result.update("/".join(parts[: i + 1]) for i in range(len(parts)))
    return result


def player_files(all_files: list[str]) -> list[str]:
    """The player's files: its folders whole, plus what they reference outside them and the
    addon (repeated until nothing new is named)."""
    in_roots = [p for p in all_files if p.split("/")[0] in PLAYER_ROOTS or _under_root(p)]
    chosen = set(in_roots)
    existing = set(all_files)
    pending = list(chosen)
    while pending:
        path = pending.pop()
        if not is_text(path):
            continue
        for ref in references((ROOT / path).read_bytes()):
            target = ref[len("res://") :]
            if target in existing and target not in chosen and not target.startswith(ADDON + "/"):
                chosen.add(target)
                pending.append(target)
                # A script's or resource's .uid / .import side file travels with it.
                for side in (target + ".uid", target + ".import"):
                    if side in existing and side not in chosen:
                        chosen.add(side)
    return sorted(chosen)


def _under_root(path: str) -> bool:
    return any(path.startswith(root + "/") for root in PLAYER_ROOTS)


def relocation_pattern(moved: list[str]) -> re.Pattern[str]:
    """Matches `res://` + a moved folder or file, longest first."""
    heads = [root + "/" for root in PLAYER_ROOTS]
    heads += [p for p in moved if not _under_root(p)]
    alternation = "|".join(re.escape(h) for h in sorted(set(heads), key=len, reverse=True))
    return re.compile(r"res://(" + alternation + ")")


def build_addon(all_files: list[str], ver: str) -> Download:
    """The game developer's download: the framework and the ready player, all under
    addons/ultraversal/."""
    download = Download(f"ultraversal-addon-{ver}")
    pattern = relocation_pattern(player_files(all_files))
    sources = addon_sources(all_files)
    for target, source in sorted(sources.items()):
        data = (ROOT / source).read_bytes()
        if is_text(target):
            data = pattern.sub(r"res://" + KIT + r"/\1", data.decode("utf-8")).encode("utf-8")
        download.files[target] = data
    check_addon(download)
    return download


def check_addon(download: Download) -> None:
    """Refuses an addon download that would not work where the installer puts it."""
    problems = []
    outside = [p for p in download.files if not p.startswith(ADDON + "/")]
    if outside:
        problems.append("files outside " + ADDON + ": " + ", ".join(outside))
    if f"{KIT}/{PLAYER_SCENE}" not in download.files:
        problems.append(f"no player scene at {KIT}/{PLAYER_SCENE}")
    names = set(download.files)
    folders = folders_of(names)
    for path, data in sorted(download.files.items()):
        if not is_text(path):
            continue
        for ref in sorted(references(data)):
            if not resolves(ref, names, folders):
                problems.append(f"{path}: {ref} is not in the download")
    declared: dict[str, str] = {}
    for path, data in download.files.items():
        if path.endswith(".gd"):
            for name in CLASS_NAME.findall(data.decode("utf-8")):
                if name in declared:
                    problems.append(f"class_name {name} in {declared[name]} and {path}")
                declared[name] = path
    if problems:
        raise PackageError("addon download refused:\n  " + "\n  ".join(problems))


def build_project(all_files: list[str], ver: str) -> Download:
    """The learner's download: every file of the project that `git archive` would export."""
    download = Download(f"ultraversal-project-{ver}")
    ignored = export_ignored(all_files)
    for path in all_files:
        if path not in ignored:
            download.files[path] = (ROOT / path).read_bytes()
    problems = [p for p in download.files if p.startswith((".godot/", "out/", ".cache/"))]
    if "project.godot" not in download.files:
        problems.append("no project.godot")
    if problems:
        raise PackageError("project download refused: " + ", ".join(problems))
    return download


def write_zip(download: Download, out: Path) -> Path:
    """Writes the download as <name>.zip with one top folder <name>/ (directory entries
    included, as in a repository archive)."""
    path = out / f"{download.name}.zip"
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED, compresslevel=9) as archive:
        top = download.name + "/"
        entries = {top}
        for folder in folders_of(set(download.files)):
            entries.add(top + folder + "/")
        for folder in sorted(entries):
            info = zipfile.ZipInfo(folder, ZIP_TIME)
            info.external_attr = (0o40755 << 16) | 0x10
            archive.writestr(info, b"")
        for name, data in sorted(download.files.items()):
            info = zipfile.ZipInfo(top + name, ZIP_TIME)
            info.compress_type = zipfile.ZIP_DEFLATED
            mode = 0o755 if (ROOT / name).is_file() and os.access(ROOT / name, os.X_OK) else 0o644
            info.external_attr = (0o100000 | mode) << 16
            archive.writestr(info, data)
    return path


def repository_url(given: str | None) -> str:
    """The public repository's URL: --repository, else git's `origin`, else a placeholder."""
    if given:
        return given.rstrip("/")
    try:
        url = git("remote", "get-url", "origin").decode().strip()
    except subprocess.CalledProcessError:
        return DEFAULT_REPOSITORY
    url = re.sub(r"^git@github\.com:", "https://github.com/", url)
    return url.removesuffix(".git")


def write_listings(kind: str, ver: str, repository: str, out: Path) -> list[Path]:
    """Stamps the version and the repository into docs/asset_library/<kind>.md/.json."""
    written = []
    for suffix in (".md", ".json"):
        source = LISTINGS / f"{kind}{suffix}"
        text = source.read_text(encoding="utf-8")
        text = text.replace("@VERSION@", ver).replace("@REPOSITORY@", repository)
        if suffix == ".json":
            listing = json.loads(text)
            if listing.get("version_string") != ver:
                raise PackageError(f"{source}: version_string is not {ver}")
        target = out / f"ultraversal-{kind}-{ver}{suffix}"
        target.write_text(text, encoding="utf-8")
        written.append(target)
    return written


def tree_of(download: Download) -> str:
    """A git tree object holding the download's files (written to the object store only)."""
    index = ROOT / ".git-package-index"
    env = dict(os.environ, GIT_INDEX_FILE=str(index))
    try:
        index.unlink(missing_ok=True)
        lines = []
        for name, data in sorted(download.files.items()):
            blob = git("hash-object", "-w", "--stdin", stdin=data).decode().strip()
            mode = "100755" if os.access(ROOT / name, os.X_OK) and (ROOT / name).is_file() else "100644"
            lines.append(f"{mode} {blob}\t{name}")
        git("update-index", "--add", "--index-info", stdin="\n".join(lines).encode(), env=env)
        return git("write-tree", env=env).decode().strip()
    finally:
        index.unlink(missing_ok=True)


def commit_branch(download: Download, branch: str, ver: str) -> str:
    """Commits the download's tree on `branch` (parent: its previous tip) and returns the commit."""
    tree = tree_of(download)
    ref = f"refs/heads/{branch}"
    args = ["commit-tree", tree, "-m", f"Asset Library download: Ultraversal addon {ver}"]
    try:
        parent = git("rev-parse", "--verify", "--quiet", ref).decode().strip()
        if git("rev-parse", parent + "^{tree}").decode().strip() == tree:
            return parent
        args += ["-p", parent]
    except subprocess.CalledProcessError:
        pass
    commit = git(*args).decode().strip()
    git("update-ref", ref, commit)
    return commit


def addon_sources(all_files: list[str]) -> dict[str, str]:
    """The addon download's files: path in the download -> the repository file it is made from."""
    sources: dict[str, str] = {}
    for path in all_files:
        if path.startswith(ADDON + "/"):
            sources[path] = path
    for path in player_files(all_files):
        sources[f"{KIT}/{path}"] = path
    for source, target in ADDON_DOCS.items():
        if (ROOT / source).is_file():
            sources[target] = source
    return sources


def print_manifest() -> int:
    """Prints {"addon": {download path: source}, "project": [paths]} (nothing is written)."""
    files = project_files()
    ignored = export_ignored(files)
    manifest = {
        "addon": addon_sources(files),
        "project": [p for p in files if p not in ignored],
    }
    print(json.dumps(manifest, indent=None, sort_keys=True))
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--out", default=str(ROOT / "out" / "package"))
    parser.add_argument("--repository", help="public repository URL for the listings")
    parser.add_argument("--branch", help="also commit the addon download on this branch")
    parser.add_argument("--list", action="store_true", help="print every file of both zips")
    parser.add_argument(
        "--manifest", action="store_true", help="print both downloads' files as JSON, write nothing"
    )
    args = parser.parse_args()
    if args.manifest:
        return print_manifest()
    out = Path(args.out)
    out.mkdir(parents=True, exist_ok=True)
    try:
        ver = version()
        files = project_files()
        addon = build_addon(files, ver)
        project = build_project(files, ver)
        repository = repository_url(args.repository)
        for kind, download in (("addon", addon), ("project", project)):
            path = write_zip(download, out)
            size = path.stat().st_size
            print(f"package: {path.relative_to(ROOT) if path.is_relative_to(ROOT) else path}"
                  f" ({len(download.files)} files, {size / 1024:.0f} KiB)")
            for listing in write_listings(kind, ver, repository, out):
                print(f"package: {listing.name}")
            if args.list:
                for name in sorted(download.files):
                    print(f"  {name}")
        if args.branch:
            commit = commit_branch(addon, args.branch, ver)
            print(f"package: branch {args.branch} at {commit} (the addon listing's download commit)")
    except PackageError as error:
        print(f"package: {error}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
