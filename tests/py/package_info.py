"""package.xml as catkin_pkg reads it, beside Cargo.toml, for tests/colcon_package.rs.

Usage: package_info.py DIR. Prints one JSON object: catkin_pkg's name, version, format,
licenses, build type, exec dependencies and validation warnings, and Cargo.toml's
package name, version, license and binaries. Exits non-zero when catkin_pkg refuses the
manifest (parse or validate error).
"""

import json
import pathlib
import sys
import tomllib
import warnings

from catkin_pkg.package import parse_package


def main(directory):
    root = pathlib.Path(directory)
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter('always')
        pkg = parse_package(str(root / 'package.xml'))
        messages = []
        pkg.validate(warnings=messages)
    cargo = tomllib.loads((root / 'Cargo.toml').read_text())
    package = cargo['package']
    print(json.dumps({
        'name': pkg.name,
        'version': pkg.version,
        'format': pkg.package_format,
        'licenses': [str(x) for x in pkg.licenses],
        'build_type': pkg.get_build_type(),
        'exec_depends': sorted(d.name for d in pkg.exec_depends),
        'build_depends': sorted(d.name for d in pkg.build_depends),
        'maintainers': [m.email for m in pkg.maintainers],
        'warnings': messages + [str(w.message) for w in caught],
        'cargo': {
            'name': package['name'],
            'version': package['version'],
            'license': package.get('license'),
            'bins': [b['name'] for b in cargo.get('bin', [])],
            'install_to_share':
                package.get('metadata', {}).get('ros', {}).get('install_to_share', []),
        },
    }))


if __name__ == '__main__':
    main(sys.argv[1])
