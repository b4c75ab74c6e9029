#!/usr/bin/env python3
"""Resolve every rosdep key of package.xml on each platform reset_uio is written for.

  python3 rosdep/resolve_keys.py [--package DIR] [--custom FILE] [--platform OS:CODENAME]...
  python3 rosdep/resolve_keys.py --prove-gaps

The first form resolves the package's keys as `rosdep install --from-paths DIR` would on
ubuntu:focal (ROS Noetic) and debian:bookworm (ROS 1 from Debian), with no network: the
rules are the repo's files only, loaded in the order a user's sources list has them:
rosdep/upstream/debian.yaml (Debian's own file, tag `debian`), rosdep/upstream/base.yaml and
python.yaml (upstream's), the custom file (rosdep/reset_uio.yaml, the user's
50-reset_uio.list), and the ROS packages of rosdep/upstream/noetic/distribution.yaml. It lists
every key per platform, says which resolve to nothing to install, and exits 1 if any key is
unresolved on any platform. Every step is rosdep2's own code (update_sources_list, the
DataSourceMatcher, RosdepLookup, the installers' resolve), with the platform's environment
(ROS_DISTRO, which also picks the sources, and package.xml conditions) set as there.

--prove-gaps shows the check fails when it should: it reruns the first form on copies of the
inputs, each with one gap (a rule dropped from the custom file for one platform, a key no rule
knows), and exits 0 only if each run fails on exactly that key and platform.
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
REPO = os.path.dirname(HERE)
UPSTREAM = os.path.join(HERE, 'upstream')
# What each platform's shell has set when `rosdep install` runs there: Noetic's setup.bash on
# focal, Debian's ros_environment (ROS_DISTRO=Debian) on bookworm.
PLATFORMS = {
    'ubuntu:focal': {'ROS_DISTRO': 'noetic', 'ROS_VERSION': '1', 'ROS_PYTHON_VERSION': '3'},
    'debian:bookworm': {'ROS_DISTRO': 'Debian', 'ROS_VERSION': '1', 'ROS_PYTHON_VERSION': '3'},
}


def sources_list(custom):
    """The sources as a user's /etc/ros/rosdep/sources.list.d has them, in its file order."""
    return ''.join([
        'yaml file://%s debian\n' % os.path.join(UPSTREAM, 'debian.yaml'),       # 10-debian.list
        'yaml file://%s\n' % os.path.join(UPSTREAM, 'base.yaml'),                 # 20-default.list
        'yaml file://%s\n' % os.path.join(UPSTREAM, 'python.yaml'),
        'yaml file://%s\n' % os.path.abspath(custom),                             # 50-reset_uio.list
    ])


def build_cache(work, custom):
    """`rosdep update --rosdistro noetic` into WORK from the repo's files only; returns the cache.

    ROS_HOME and ROSDEP_SOURCE_PATH point into WORK, so rospkg's own rosdep view (it splits a
    package.xml's keys into ROS and system ones) reads the same cache, and nothing else is read.
    """
    sources = os.path.join(work, 'sources.list.d')
    os.makedirs(sources)
    with open(os.path.join(sources, '20-reset_uio.list'), 'w') as f:
        f.write(sources_list(custom))
    os.environ['ROS_HOME'] = os.path.join(work, 'ros_home')
    os.environ['ROSDEP_SOURCE_PATH'] = sources
    os.environ['ROSDISTRO_INDEX_URL'] = 'file://' + os.path.join(UPSTREAM, 'index-v4.yaml')
    from rosdep2.sources_list import get_sources_cache_dir, update_sources_list
    failures = []
    update_sources_list(sources_list_dir=sources, sources_cache_dir=get_sources_cache_dir(),
                        error_handler=lambda source, e: failures.append('%s: %s' % (source.url, e)),
                        ros_distro='noetic', quiet=True)
    if failures:
        raise SystemExit('resolve_keys: a rosdep source did not load:\n  ' + '\n  '.join(failures))
    return get_sources_cache_dir()


def resolve_on(platform, package_dir, cache):
    """[(key, installer, packages or None, error)] for the package's keys on PLATFORM."""
    import rospkg
    from rosdep2 import create_default_installer_context
    from rosdep2.lookup import RosdepLookup, ResolutionError
    from rosdep2.sources_list import DataSourceMatcher, SourcesListLoader
    os_name, codename = platform.split(':')
    os.environ.update(PLATFORMS[platform])
    # The tags rosdep picks sources by on that machine: ROS_DISTRO, OS name, codename.
    matcher = DataSourceMatcher.create_default(os_override=(os_name, codename))
    loader = SourcesListLoader.create_default(matcher=matcher, sources_cache_dir=cache)
    lookup = RosdepLookup.create_from_rospkg(
        rospack=rospkg.RosPack(ros_paths=[package_dir]),
        rosstack=rospkg.RosStack(ros_paths=[package_dir]), sources_loader=loader)
    context = create_default_installer_context()
    context.set_os_override(os_name, codename)
    names = lookup.get_loader().get_loadable_resources()
    if len(names) != 1:
        raise SystemExit('resolve_keys: expected one package in %s, found %s' % (package_dir, names))
    name = names[0]
    keys = sorted(set(lookup.get_rosdeps(name, implicit=False)))  # conditions evaluated
    results, seen = [], set()
    while keys:
        key = keys.pop(0)
        if key in seen:
            continue
        seen.add(key)
        try:
            installer, packages, depends = lookup.resolve(key, name, context)
            results.append((key, installer, list(packages), None))
            keys.extend(depends)   # a rule's own `depends`, as rosdep install follows them
        except ResolutionError as e:
            results.append((key, None, None, e.args[0]))
    return name, results


def check(package_dir, custom, platforms):
    work = tempfile.mkdtemp(prefix='ruio_resolve_')
    try:
        cache = build_cache(work, custom)
        unresolved = 0
        from rosdep2.core import InvalidData
        for platform in platforms:
            try:
                name, results = resolve_on(platform, package_dir, cache)
            except InvalidData as e:
                print('resolve_keys: %s: invalid rosdep data (%s): %s' % (platform, e.origin, e))
                return 1
            bad = [r for r in results if r[3] is not None]
            unresolved += len(bad)
            print('%s (ROS_DISTRO=%s): %s: %d keys, %d resolved, %d unresolved' % (
                platform, PLATFORMS[platform]['ROS_DISTRO'], name, len(results),
                len(results) - len(bad), len(bad)))
            for key, installer, packages, error in results:
                if error is not None:
                    print('  UNRESOLVED %s %s: %s' % (platform, key, error))
                elif not packages:
                    print('  %s -> nothing to install (%s rule [])' % (key, installer))
        return 1 if unresolved else 0
    finally:
        shutil.rmtree(work, ignore_errors=True)


def prove_gaps():
    """Each gap must fail the check on exactly its key and platform."""
    custom = os.path.join(HERE, 'reset_uio.yaml')
    with open(custom) as f:
        rules = yaml.safe_load(f)
    work = tempfile.mkdtemp(prefix='ruio_gaps_')
    made_up = 'reset_uio_no_such_rosdep_key'
    cases = []
    # CSDP's rule dropped for one OS (for focal: the state before its empty rule).
    for os_name, platform in (('ubuntu', 'ubuntu:focal'), ('debian', 'debian:bookworm')):
        copy = {k: dict(v) for k, v in rules.items()}
        del copy['libsdp-dev'][os_name]
        path = os.path.join(work, 'no_%s_rule.yaml' % os_name)
        with open(path, 'w') as f:
            yaml.safe_dump(copy, f)
        cases.append(('libsdp-dev without its %s rule' % os_name, REPO, path,
                      {(platform, 'libsdp-dev')}))
    # A package.xml key that no source knows: unresolved on both.
    pkg = os.path.join(work, 'reset_uio')
    os.makedirs(pkg)
    with open(os.path.join(REPO, 'package.xml')) as f:
        xml = f.read()
    with open(os.path.join(pkg, 'package.xml'), 'w') as f:
        f.write(xml.replace('<depend>roscpp</depend>',
                            '<depend>%s</depend>\n  <depend>roscpp</depend>' % made_up, 1))
    cases.append(('package.xml with the made-up key %s' % made_up, pkg, custom,
                  {(p, made_up) for p in PLATFORMS}))
    failed = 0
    try:
        for what, package_dir, rules_file, expected in cases:
            run = subprocess.run([sys.executable, os.path.abspath(__file__), '--package', package_dir,
                                  '--custom', rules_file], stdout=subprocess.PIPE,
                                 stderr=subprocess.STDOUT, universal_newlines=True)
            got = {tuple(line.split()[1:3]) for line in run.stdout.splitlines()
                   if line.startswith('  UNRESOLVED ')}
            got = {(p, k.rstrip(':')) for p, k in got}
            ok = run.returncode == 1 and got == expected
            failed += not ok
            print('%s: %s: exit %d, unresolved %s (expected %s)' % (
                'ok' if ok else 'WRONG', what, run.returncode,
                sorted(got) or 'none', sorted(expected)))
            if not ok:
                print('  ' + run.stdout.replace('\n', '\n  '))
    finally:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if failed else 0


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--package', default=REPO, help='folder holding package.xml (default: this repo)')
    parser.add_argument('--custom', default=os.path.join(HERE, 'reset_uio.yaml'),
                        help='the custom rosdep file (default: rosdep/reset_uio.yaml)')
    parser.add_argument('--platform', action='append', choices=sorted(PLATFORMS),
                        help='OS:CODENAME (default: all of them)')
    parser.add_argument('--prove-gaps', action='store_true',
                        help='check that a key unresolvable on one platform fails the check')
    args = parser.parse_args()
    if args.prove_gaps:
        return prove_gaps()
    return check(os.path.abspath(args.package), args.custom, args.platform or sorted(PLATFORMS, reverse=True))


if __name__ == '__main__':
    sys.exit(main())
