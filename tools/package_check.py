#!/usr/bin/env python3
"""Installs the two downloads of `make package` as a user would and plays them (`make package-check`).

For each zip in out/package/ (the version of addons/ultraversal/plugin.cfg):
  addon    unpacked into a new, existing-looking game project the way the editor's installer does
           (the zip's one top folder stripped; nothing of the user's may be overwritten), imported,
           the plugin enabled through the editor (tools/package_check/enabler), the editor opened
           again, then a level of the user's own (a floor and the ready player, W held 2 s; F3, F4,
           F5) played headless (tools/package_check/user_level.gd): the player moves >= 1 m;
           the plugin's player maker makes a player from a skeleton of the user's and it walks
  project  unpacked into an empty folder, imported, opened in the editor, its main scene run for
           300 frames
  archive  the addon zip holds what `git archive` of its tree gives (the asset-library branch's
           commit), the project zip what `git archive HEAD` gives (checked on a clean tree)
Every Godot run must print no ERROR / SCRIPT ERROR line. Each step is a test case of a JUnit
report (--junit, read by tools/summary.py in `make test`); the steps' times are printed.

Usage: package_check.py [--junit out/package_junit.xml] [--work out/package-check]
"""
from __future__ import annotations

import argparse
import io
import re
import shutil
import subprocess
import sys
import tarfile
import time
import xml.etree.ElementTree as ET
import zipfile
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import package  # noqa: E402  (tools/package.py: the same file lists and version)

ROOT = package.ROOT
GODOT = str(ROOT / "tools" / "godot.sh")
CHECK_TOOLS = ROOT / "tools" / "package_check"
ENABLER = "package_check_enabler"
# An engine or script error as Godot prints it.
ERROR_LINE = re.compile(r"^\s*(ERROR|SCRIPT ERROR|USER ERROR|USER SCRIPT ERROR|Parse Error)\b")
# Files an existing game project has that the addon must not overwrite.
USER_FILES = {
    "project.godot": None,
    "icon.svg": '<svg xmlns="http://www.w3.org/2000/svg" width="16" height="16"/>\n',
    "README.md": "# My game\n",
    "LICENSE": "All rights reserved.\n",
    "scenes/player/player.tscn": None,
    "states/idle.gd": "extends Node\n",
}
USER_PROJECT = """; A game project made with Godot's Project Manager, before the addon is installed.
config_version=5

[application]

config/name="My Game"
config/features=PackedStringArray("4.6", "Forward Plus")
config/icon="res://icon.svg"
"""
USER_SCENE = """[gd_scene format=3]

[node name="Player" type="Node3D"]
"""


class CheckFailed(Exception):
    """A step's failure, with what to print."""


class Report:
    """The steps run, their times and failures, as printed lines and a JUnit file."""

    def __init__(self) -> None:
        self.cases: list[tuple[str, float, str | None, bool]] = []

    def run(self, name: str, step, *args) -> bool:
        began = time.monotonic()
        failure: str | None = None
        skipped = False
        try:
            result = step(*args)
            skipped = result == "skipped"
        except CheckFailed as error:
            failure = str(error)
        except (OSError, subprocess.SubprocessError, zipfile.BadZipFile) as error:
            failure = f"{type(error).__name__}: {error}"
        seconds = time.monotonic() - began
        self.cases.append((name, seconds, failure, skipped))
        verdict = "skipped" if skipped else ("FAILED" if failure else "ok")
        print(f"package-check: {name} {verdict} ({seconds:.1f} s)", flush=True)
        if failure:
            for line in failure.splitlines()[:40]:
                print(f"    {line}")
        return failure is None

    def write_junit(self, path: Path) -> None:
        suite = ET.Element("testsuite", name="package_check", tests=str(len(self.cases)))
        for name, seconds, failure, skipped in self.cases:
            case = ET.SubElement(
                suite, "testcase", classname="package_check", name=name, time=f"{seconds:.2f}"
            )
            if failure:
                ET.SubElement(case, "failure", message=failure.splitlines()[0]).text = failure
            elif skipped:
                ET.SubElement(case, "skipped")
        path.parent.mkdir(parents=True, exist_ok=True)
        root = ET.Element("testsuites")
        root.append(suite)
        ET.ElementTree(root).write(path, encoding="utf-8", xml_declaration=True)


def godot(project: Path, *args: str, fixed: bool = False, timeout: float = 240) -> str:
    """Runs the project's Godot on `project`; returns its output; fails on an error line or a
    non-zero exit."""
    command = [GODOT] + (["--fixed"] if fixed else []) + ["--headless", "--path", str(project.resolve())]
    command += list(args)
    try:
        done = subprocess.run(
            command, capture_output=True, text=True, timeout=timeout, cwd=project
        )
    except subprocess.TimeoutExpired as error:
        raise CheckFailed(f"{' '.join(args)}: no exit after {timeout:.0f} s") from error
    output = done.stdout + done.stderr
    errors = [line for line in output.splitlines() if ERROR_LINE.match(line)]
    if errors or done.returncode != 0:
        context = _error_context(output.splitlines())
        raise CheckFailed(
            f"godot {' '.join(args)}: exit {done.returncode}, {len(errors)} error lines\n{context}"
        )
    return output


def _error_context(lines: list[str]) -> str:
    """The error lines with the line after each (Godot prints the source location there)."""
    shown = []
    for i, line in enumerate(lines):
        if ERROR_LINE.match(line):
            shown += lines[i : i + 2]
    return "\n".join(shown[:30]) or "\n".join(lines[-15:])


def install(zip_path: Path, project: Path) -> list[str]:
    """Unpacks the zip as the editor's Asset Library installer does: the one top folder
    stripped, every file written at its path under the project. Returns the paths written."""
    with zipfile.ZipFile(zip_path) as archive:
        names = [n for n in archive.namelist() if not n.endswith("/")]
        tops = {n.split("/", 1)[0] for n in archive.namelist()}
        if len(tops) != 1:
            raise CheckFailed(f"{zip_path.name}: {len(tops)} top folders, not one")
        written = []
        for name in names:
            relative = name.split("/", 1)[1]
            target = project / relative
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_bytes(archive.read(name))
            written.append(relative)
    return written


def make_user_project(project: Path) -> dict[str, bytes]:
    """An existing game's project: its own settings, icon, readme, a player scene and a state."""
    shutil.rmtree(project, ignore_errors=True)
    project.mkdir(parents=True)
    for name, text in USER_FILES.items():
        if text is None:
            text = USER_PROJECT if name == "project.godot" else USER_SCENE
        (project / name).parent.mkdir(parents=True, exist_ok=True)
        (project / name).write_text(text, encoding="utf-8")
    return {name: (project / name).read_bytes() for name in USER_FILES}


def check_addon_install(zip_path: Path, project: Path) -> None:
    before = make_user_project(project)
    with zipfile.ZipFile(zip_path) as archive:
        relative = {n.split("/", 1)[1] for n in archive.namelist() if not n.endswith("/")}
    clashes = sorted(relative & set(before))
    top_files = sorted(p for p in relative if "/" not in p)
    outside = sorted(p for p in relative if not p.startswith(package.ADDON + "/"))
    if clashes or top_files or outside:
        raise CheckFailed(
            f"would overwrite {clashes}; top-level files {top_files}; outside the addon {outside}"
        )
    install(zip_path, project)
    changed = [name for name, data in before.items() if (project / name).read_bytes() != data]
    if changed:
        raise CheckFailed(f"the install changed the user's {changed}")
    print(f"    installed {len(relative)} files under {package.ADDON}/")


def check_import(project: Path) -> None:
    godot(project, "--import")


def check_enable(project: Path) -> None:
    target = project / "addons" / ENABLER
    shutil.copytree(CHECK_TOOLS / "enabler", target, dirs_exist_ok=True)
    settings = project / "project.godot"
    settings.write_text(
        settings.read_text(encoding="utf-8")
        + f'\n[editor_plugins]\n\nenabled=PackedStringArray("res://addons/{ENABLER}/plugin.cfg")\n',
        encoding="utf-8",
    )
    output = godot(project, "--editor", timeout=300)
    shutil.rmtree(target)
    text = settings.read_text(encoding="utf-8")
    # The enabler's own entry goes; what the editor wrote for Ultraversal stays.
    text = re.sub(rf'"res://addons/{ENABLER}/plugin\.cfg",?\s*', "", text)
    settings.write_text(text, encoding="utf-8")
    # The editor names the autoload's script by its uid (the .uid file's) or by its path.
    script = f"{package.ADDON}/state_machine/state_machine.gd"
    uid = (project / (script + ".uid")).read_text(encoding="utf-8").strip()
    autoloads = (f'StateMachine="*res://{script}"', f'StateMachine="*{uid}"')
    missing = [] if any(a in text for a in autoloads) else [autoloads[0]]
    if f'"res://{package.ADDON}/plugin.cfg"' not in text:
        missing.append(f"res://{package.ADDON}/plugin.cfg in editor_plugins/enabled")
    if "PACKAGE_CHECK plugin enabled: true" not in output or missing:
        raise CheckFailed(f"after enabling, project.godot lacks {missing}\n{output[-800:]}")


def check_editor(project: Path) -> None:
    godot(project, "--editor", "--quit-after", "120", timeout=300)


def check_user_level(project: Path) -> None:
    shutil.copy(CHECK_TOOLS / "user_level.gd", project / "user_level_check.gd")
    output = godot(project, "--script", "res://user_level_check.gd", fixed=True)
    for line in output.splitlines():
        if line.startswith("PACKAGE_CHECK"):
            print(f"    {line}")


def check_project_install(zip_path: Path, project: Path) -> None:
    shutil.rmtree(project, ignore_errors=True)
    project.mkdir(parents=True)
    written = install(zip_path, project)
    unwanted = [
        p
        for p in written
        if p.startswith((".godot/", ".cache/", ".venv/", "out/", "addons/gd-tools", "tests/"))
    ]
    missing = [p for p in ("project.godot", "icon.svg", "README.md", "LICENSE") if p not in written]
    tutorials = {p.split("/")[1] for p in written if p.startswith("tutorials/")}
    repo_tutorials = {p.name for p in (ROOT / "tutorials").iterdir() if p.is_dir()}
    pictures = {p for p in written if p.endswith(".jpg")}
    repo_pictures = {
        str(p.relative_to(ROOT)) for p in ROOT.glob("**/images/*.jpg") if _in_template(p)
    }
    problems = []
    if unwanted:
        problems.append(f"holds {unwanted[:5]}")
    if missing:
        problems.append(f"lacks {missing}")
    if tutorials != repo_tutorials:
        problems.append(f"tutorials {sorted(tutorials)} != {sorted(repo_tutorials)}")
    if not repo_pictures <= pictures:
        problems.append(f"pictures missing: {sorted(repo_pictures - pictures)[:5]}")
    if problems:
        raise CheckFailed("; ".join(problems))
    numbered = [t for t in tutorials if t[:1].isdigit()]  # tutorials/common/ is their scaffolding
    print(f"    {len(written)} files, {len(numbered)} tutorials, {len(pictures)} pictures")


def _in_template(path: Path) -> bool:
    relative = path.relative_to(ROOT).parts
    return relative[0] in ("scenes", "tutorials") and ".godot" not in relative


def check_main_scene(project: Path) -> None:
    output = godot(project, "--quit-after", "300", fixed=True, timeout=300)
    if "Godot Engine" not in output:
        raise CheckFailed("Godot printed nothing")


def check_refusals() -> None:
    """tools/package.py refuses an addon download that would break where it is installed."""
    good = package.build_addon(package.project_files(), package.version())
    player = f"{package.KIT}/{package.PLAYER_SCENE}"
    broken = {
        "a res:// path to a file it lacks": {
            player: good.files[player] + b'\n[ext_resource path="res://states/missing.gd"]\n'
        },
        "a file outside the addon": {"scenes/levels/course.tscn": b""},
        "two scripts with one class_name": {
            f"{package.KIT}/states/copy.gd": b"class_name ParkourMoving\nextends Node\n"
        },
    }
    accepted = []
    for what, change in broken.items():
        download = package.Download(good.name, dict(good.files, **change))
        try:
            package.check_addon(download)
            accepted.append(what)
        except package.PackageError:
            pass
    missing_player = package.Download(good.name, dict(good.files))
    del missing_player.files[player]
    try:
        package.check_addon(missing_player)
        accepted.append("no player scene")
    except package.PackageError:
        pass
    if accepted:
        raise CheckFailed("accepted a download with " + ", ".join(accepted))


def check_archives(addon_zip: Path, project_zip: Path) -> str | None:
    """The zips hold what `git archive` gives for the listings' commits."""
    ver = package.version()
    files = package.project_files()
    tree = package.tree_of(package.build_addon(files, ver))
    archived = _archive_names(tree)
    if archived != _zip_names(addon_zip):
        raise CheckFailed(f"addon: git archive of its tree differs: {_diff(archived, addon_zip)}")
    dirty = package.git("status", "--porcelain", "--untracked-files=normal").decode().strip()
    if dirty:
        print("    project: the tree has uncommitted changes, git archive HEAD not compared")
        return "skipped"
    archived = _archive_names("HEAD")
    if archived != _zip_names(project_zip):
        raise CheckFailed(f"project: git archive HEAD differs: {_diff(archived, project_zip)}")
    return None


def _archive_names(treeish: str) -> set[str]:
    listing = package.git("archive", "--format=tar", treeish)
    with tarfile.open(fileobj=io.BytesIO(listing)) as tar:
        return {m.name for m in tar.getmembers() if m.isfile()}


def _zip_names(path: Path) -> set[str]:
    with zipfile.ZipFile(path) as archive:
        return {n.split("/", 1)[1] for n in archive.namelist() if not n.endswith("/")}


def _diff(archived: set[str], zip_path: Path) -> str:
    names = _zip_names(zip_path)
    return f"only in the archive {sorted(archived - names)[:5]}, only in the zip {sorted(names - archived)[:5]}"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--junit", default=str(ROOT / "out" / "package_junit.xml"))
    parser.add_argument("--work", default=str(ROOT / "out" / "package-check"))
    parser.add_argument("--packages", default=str(ROOT / "out" / "package"))
    args = parser.parse_args()
    ver = package.version()
    packages, work = Path(args.packages).resolve(), Path(args.work).resolve()
    addon_zip = packages / f"ultraversal-addon-{ver}.zip"
    project_zip = packages / f"ultraversal-project-{ver}.zip"
    addon, project = work / "addon_user_project", work / "project_template"
    report = Report()
    began = time.monotonic()
    if report.run("addon_install", check_addon_install, addon_zip, addon):
        if report.run("addon_import", check_import, addon) and report.run(
            "addon_enable_plugin", check_enable, addon
        ):
            report.run("addon_editor_opens", check_editor, addon)
            report.run("addon_user_level_plays", check_user_level, addon)
    if report.run("project_install", check_project_install, project_zip, project):
        if report.run("project_import", check_import, project):
            report.run("project_editor_opens", check_editor, project)
            report.run("project_main_scene_runs", check_main_scene, project)
    report.run("package_refuses_broken_downloads", check_refusals)
    report.run("archives_match_listings", check_archives, addon_zip, project_zip)
    report.write_junit(Path(args.junit))
    failed = sum(1 for case in report.cases if case[2])
    print(
        f"package-check: {len(report.cases) - failed} passed, {failed} failed"
        f" in {time.monotonic() - began:.0f} s"
    )
    return 0 if failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
