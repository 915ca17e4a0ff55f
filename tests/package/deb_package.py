#!/usr/bin/env python3
"""The .deb, built and taken apart: deb_package.py BUILD_DIR WORK_DIR VERSION [ARCH]

ARCH (default: this machine's, dpkg --print-architecture) is the package's Debian architecture:
arm64 or armhf for a cross build tree (build-cross-aarch64, build-cross-armhf), whose packaged
programs then run under qemu-user and whose Depends dpkg-shlibdeps derives from the multiarch
libraries of that architecture (.ci/deps cross installs them).

Builds the package from the release tree with cpack (no second build), extracts it into a
scratch root with `dpkg -x` and checks, against the lists stated here:
  - the control fields, and Depends against dpkg-shlibdeps run on the packaged programs;
  - the file list, exactly, and the modes of programs and data;
  - the control members (`dpkg-deb -I`): conffiles, the maintainer scripts (executable, sh -n),
    and the system user postinst makes, made for real by systemd-sysusers in the scratch root;
  - the unit's keys (least privilege, reload, restart, the CAN device of the packaged config)
    and `systemd-analyze verify` on it;
  - the packaged config names exactly the packaged rule file; the packaged firmware's --check
    runs on a copy of it whose /usr/share/stiffis/ paths point into the scratch root, and the
    packaged CLI checks the packaged rules.
Prints the package's size, its file list and the time taken; exits 1 naming every failure.
"""
# readme-tests: debian-package
import os
import re
import shutil
import subprocess
import sys
import time

EXPECTED_FILES = """
etc/stiffis/stiffis.conf
lib/systemd/system/stiffis-firmware.service
usr/bin/stiffis
usr/bin/stiffis-firmware
usr/bin/stiffis-hostsim
usr/lib/sysusers.d/stiffis.conf
usr/share/doc/stiffis/examples/60-stiffis-rmem.conf
usr/share/doc/stiffis/examples/80-can0.network
usr/share/stiffis/rules/calibration/README.md
usr/share/stiffis/rules/calibration/ur5e_study_fea.csv
usr/share/stiffis/rules/figures/README.md
usr/share/stiffis/rules/figures/stability_deformation_damping.png
usr/share/stiffis/rules/figures/stability_stiffness_damping.png
usr/share/stiffis/rules/figures/stability_stiffness_deformation.png
usr/share/stiffis/rules/robots/ur5e.robot
usr/share/stiffis/rules/robots/ur5e_links.robot
usr/share/stiffis/rules/ur5e_stability.fcl
usr/share/stiffis/rules/ur5e_stability.fis
usr/share/stiffis/rules/ur5e_stability_as_printed.fcl
usr/share/stiffis/stiffis.dbc
""".split()
PROGRAMS = ["usr/bin/stiffis", "usr/bin/stiffis-firmware", "usr/bin/stiffis-hostsim"]
CONFFILES = ["/etc/stiffis/stiffis.conf"]
SCRIPTS = ["postinst", "prerm", "postrm"]
UNIT = "lib/systemd/system/stiffis-firmware.service"
CONFIG = "/etc/stiffis/stiffis.conf"
FIRMWARE = "/usr/bin/stiffis-firmware"
RULES = "/usr/share/stiffis/rules/ur5e_stability.fcl"
SYSUSERS = "stiffis.conf"  # the name postinst hands systemd-sysusers
# Keys the unit must have exactly (least privilege and the service's contract).
UNIT_KEYS = {
    "ExecStart": f"{FIRMWARE} --config {CONFIG}",
    "ExecReload": "/bin/kill -HUP $MAINPID",
    "Restart": "on-failure",
    "User": "stiffis",
    "LimitMEMLOCK": "infinity",
    "CapabilityBoundingSet": "",
    "NoNewPrivileges": "yes",
}
# Keys it must not have: no capabilities granted, and no unit-wide real-time policy (the
# firmware sets SCHED_FIFO on its two real-time threads only).
UNIT_FORBIDDEN = ["AmbientCapabilities", "CPUSchedulingPolicy", "CPUSchedulingPriority"]

# The emulator a packaged program of a foreign architecture runs under (as in cmake/toolchains/).
EMULATORS = {"arm64": ["qemu-aarch64"], "armhf": ["qemu-arm"]}

failures = []


def fail(message):
    failures.append(message)


def run(command, **kwargs):
    return subprocess.run(command, capture_output=True, text=True, **kwargs)


def checked(command, **kwargs):
    result = run(command, **kwargs)
    if result.returncode != 0:
        sys.exit(f"{' '.join(command)} failed ({result.returncode}):\n{result.stdout}"
                 f"{result.stderr}")
    return result.stdout


def read_unit(path):
    """systemd's format as far as this unit uses it: [Section], Key=value, # comments; a key may
    repeat (WantedBy)."""
    keys = {}
    section = None
    for line in open(path, encoding="utf-8"):
        line = line.strip()
        if not line or line.startswith(("#", ";")):
            continue
        if line.startswith("["):
            section = line.strip("[]")
            continue
        key, sep, value = line.partition("=")
        if not sep or section is None:
            fail(f"unit: not a key=value line: {line}")
            continue
        keys.setdefault((section, key.strip()), []).append(value.strip())
    return keys


def read_config(path):
    values = {}
    for line in open(path, encoding="utf-8"):
        line = line.split("#", 1)[0].strip()
        if line:
            key, _, value = line.partition("=")
            values[key.strip()] = value.strip()
    return values


def depends_items(text):
    return sorted(item.strip() for item in text.split(",") if item.strip())


def main():
    build, work, version = sys.argv[1:4]
    native = checked(["dpkg", "--print-architecture"]).strip()
    arch = sys.argv[4] if len(sys.argv) > 4 else native
    if arch != native and arch not in EMULATORS:
        sys.exit(f"no emulator known for architecture {arch} (known: {sorted(EMULATORS)})")
    emulator = [] if arch == native else EMULATORS[arch]
    start = time.monotonic()
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    checked(["cpack", "--config", os.path.join(build, "CPackConfig.cmake"), "-B",
             os.path.join(work, "out")])
    deb = os.path.join(work, "out", f"stiffis_{version}_{arch}.deb")
    if not os.path.isfile(deb):
        sys.exit(f"cpack made no {deb}: {os.listdir(os.path.join(work, 'out'))}")
    packaged = time.monotonic()

    # Control fields.
    fields = {}
    for name in ["Package", "Version", "Architecture", "Depends", "Maintainer", "Description"]:
        fields[name] = checked(["dpkg-deb", "-f", deb, name]).strip()
    for name, want in [("Package", "stiffis"), ("Version", version), ("Architecture", arch)]:
        if fields[name] != want:
            fail(f"control: {name} is '{fields[name]}', not '{want}'")
    for name in ["Maintainer", "Description"]:
        if not fields[name]:
            fail(f"control: no {name}")

    # The file list, exactly, and who owns what.
    listing = checked(["dpkg-deb", "-c", deb]).splitlines()
    files = {}
    for line in listing:
        parts = line.split(None, 5)
        mode, owner, name = parts[0], parts[1], parts[5]
        if owner != "root/root":
            fail(f"payload: {name} is owned by {owner}, not root/root")
        if not mode.startswith("d"):
            files[os.path.normpath(name)] = mode
    got = sorted(files)
    for name in sorted(set(EXPECTED_FILES) - set(got)):
        fail(f"payload: missing {name}")
    for name in sorted(set(got) - set(EXPECTED_FILES)):
        fail(f"payload: unexpected {name}")
    for name, mode in files.items():
        want = "-rwxr-xr-x" if name in PROGRAMS else "-rw-r--r--"
        if mode != want:
            fail(f"payload: {name} has mode {mode}, not {want}")

    root = os.path.join(work, "root")
    checked(["dpkg", "-x", deb, root])

    # Control members: conffiles and maintainer scripts.
    info = checked(["dpkg-deb", "-I", deb])
    control = os.path.join(work, "control")
    checked(["dpkg-deb", "-e", deb, control])
    conffiles = open(os.path.join(control, "conffiles"), encoding="utf-8").read().split() \
        if os.path.exists(os.path.join(control, "conffiles")) else []
    if conffiles != CONFFILES:
        fail(f"control: conffiles are {conffiles}, not {CONFFILES}")
    for conffile in conffiles:
        if conffile.lstrip("/") not in files:
            fail(f"control: conffile {conffile} is not in the payload")
    for script in SCRIPTS:
        member = re.search(rf"^\s*\d+ bytes,\s+\d+ lines\s+(\*)?\s+{script}\s", info, re.M)
        if not member or not member.group(1):
            fail(f"control: {script} missing or not executable (dpkg-deb -I):\n{info}")
            continue
        syntax = run(["sh", "-n", os.path.join(control, script)])
        if syntax.returncode != 0:
            fail(f"control: {script}: sh -n: {syntax.stderr.strip()}")
    postinst = open(os.path.join(control, "postinst"), encoding="utf-8").read() \
        if os.path.exists(os.path.join(control, "postinst")) else ""
    if not re.search(rf"^\s*systemd-sysusers {re.escape(SYSUSERS)}$", postinst, re.M):
        fail(f"postinst: does not run `systemd-sysusers {SYSUSERS}`")

    # The user, as systemd-sysusers makes it from the packaged file.
    unit = os.path.join(root, UNIT)
    keys = read_unit(unit) if os.path.exists(unit) else {}
    users = run(["systemd-sysusers", f"--root={root}", SYSUSERS])
    if users.returncode != 0:
        fail(f"systemd-sysusers: {users.stderr.strip()}")
    passwd = os.path.join(root, "etc", "passwd")
    accounts = {line.split(":")[0]: line.strip().split(":")
                for line in open(passwd, encoding="utf-8")} if os.path.exists(passwd) else {}
    user = UNIT_KEYS["User"]
    if user not in accounts:
        fail(f"sysusers: no user {user} made: {sorted(accounts)}")
    else:
        uid, shell = int(accounts[user][2]), accounts[user][6]
        if not 0 < uid < 1000 or not shell.endswith("nologin"):
            fail(f"sysusers: {user} is uid {uid} with shell {shell}: not a system user")

    # The unit's keys, and systemd's own reading of it.
    config = read_config(os.path.join(root, CONFIG.lstrip("/")))
    service = {key: values for (section, key), values in keys.items() if section == "Service"}
    for key, want in UNIT_KEYS.items():
        if service.get(key) != [want]:
            fail(f"unit: {key}={service.get(key)}, want [{want!r}]")
    for key in UNIT_FORBIDDEN:
        if key in service:
            fail(f"unit: {key} must not be set: {service[key]}")
    rtprio = service.get("LimitRTPRIO", ["0"])[0]
    if not rtprio.isdigit() or int(rtprio) < int(config.get("priority", "80")):
        fail(f"unit: LimitRTPRIO={rtprio} is below the config's priority "
             f"{config.get('priority', '80')}")
    device = f"sys-subsystem-net-devices-{config.get('can_interface')}.device"
    for key in ["BindsTo", "After"]:
        if device not in keys.get(("Unit", key), []):
            fail(f"unit: [Unit] {key} does not name {device} (the config's can_interface)")
    for path in [FIRMWARE, CONFIG]:
        if path.lstrip("/") not in files:
            fail(f"unit: ExecStart's {path} is not in the package")
    # verify resolves ExecStart on this machine: a copy runs the scratch root's firmware.
    verify_dir = os.path.join(work, "verify")
    os.makedirs(verify_dir)
    if os.path.exists(unit):
        text = open(unit, encoding="utf-8").read()
        with open(os.path.join(verify_dir, os.path.basename(UNIT)), "w", encoding="utf-8") as f:
            f.write(text.replace(f"ExecStart={FIRMWARE} ", f"ExecStart={root}{FIRMWARE} "))
        verified = run(["systemd-analyze", "verify", "--man=no",
                        os.path.join(verify_dir, os.path.basename(UNIT))])
        if verified.returncode != 0 or verified.stdout or verified.stderr:
            fail(f"systemd-analyze verify ({verified.returncode}): "
                 f"{verified.stdout}{verified.stderr}".strip())

    # The packaged config, its rule file, and the packaged programs that read them.
    if config.get("rule_file") != RULES:
        fail(f"config: rule_file = {config.get('rule_file')}, not {RULES}")
    if RULES.lstrip("/") not in files:
        fail(f"config: {RULES} is not in the package")
    relocated = os.path.join(work, "stiffis.conf")
    with open(relocated, "w", encoding="utf-8") as f:
        text = open(os.path.join(root, CONFIG.lstrip("/")), encoding="utf-8").read()
        f.write(text.replace("/usr/share/stiffis/", f"{root}/usr/share/stiffis/"))
    runs = [emulator + [root + FIRMWARE, "--config", relocated, "--check"],
            emulator + [os.path.join(root, "usr/bin/stiffis"), "check", root + RULES]]
    for command in runs:
        result = run(command)
        print(f"{' '.join(command)}: {(result.stdout + result.stderr).strip()}")
        if result.returncode != 0:
            fail(f"packaged program failed ({result.returncode}): {' '.join(command)}")

    # Depends: the stated list is the one dpkg-shlibdeps derives from the programs.
    shlibs_dir = os.path.join(work, "shlibdeps")
    os.makedirs(os.path.join(shlibs_dir, "debian"))
    with open(os.path.join(shlibs_dir, "debian", "control"), "w", encoding="utf-8") as f:
        f.write("Source: stiffis\n\nPackage: stiffis\nArchitecture: any\n")
    shlibs = checked(["dpkg-shlibdeps", "-O"] + [os.path.join(root, p) for p in PROGRAMS],
                     cwd=shlibs_dir, env=dict(os.environ, DEB_HOST_ARCH=arch))
    derived = re.search(r"^shlibs:Depends=(.*)$", shlibs, re.M)
    derived = depends_items(derived.group(1)) if derived else []
    if depends_items(fields["Depends"]) != derived:
        fail(f"control: Depends is {depends_items(fields['Depends'])}; dpkg-shlibdeps says "
             f"{derived} (update CPACK_DEBIAN_PACKAGE_DEPENDS in cmake/packaging.cmake)")

    print(f"{os.path.basename(deb)}: {os.path.getsize(deb)} bytes, {len(got)} files, "
          f"Depends: {fields['Depends']}")
    for line in listing:
        print(f"  {line}")
    print(f"cpack {packaged - start:.1f} s, checks {time.monotonic() - packaged:.1f} s")
    if failures:
        print("package test FAILED:\n  " + "\n  ".join(failures))
        return 1
    print("package ok")
    return 0


if __name__ == "__main__":
    sys.exit(main())
