"""What a Python launch file declares, read with Python's ast (ROS 2's `launch` and
`launch_ros` are not on PyPI, so the file is parsed, not run), for tests/colcon_package.rs.

Usage: launch_info.py FILE. Prints one JSON object: the modules imported, the
DeclareLaunchArgument names with their defaults, and every Node(...) with its keyword
arguments. Values are literals where the file has them (names bound to literals inside
the file are followed, `+` on lists joined); anything else is {"call": name, "args": [...]}
or {"expr": source}.
"""

import ast
import json
import sys


def value(node, env):
    if isinstance(node, ast.Constant):
        return node.value
    if isinstance(node, (ast.List, ast.Tuple)):
        return [value(e, env) for e in node.elts]
    if isinstance(node, ast.Dict):
        return {value(k, env): value(v, env) for k, v in zip(node.keys, node.values)}
    if isinstance(node, ast.Name) and node.id in env:
        return env[node.id]
    if isinstance(node, ast.BinOp) and isinstance(node.op, ast.Add):
        left, right = value(node.left, env), value(node.right, env)
        if isinstance(left, list) and isinstance(right, list):
            return left + right
    if isinstance(node, ast.Call):
        return {'call': ast.unparse(node.func),
                'args': [value(a, env) for a in node.args],
                'kwargs': {k.arg: value(k.value, env) for k in node.keywords}}
    return {'expr': ast.unparse(node)}


def bindings(tree):
    """Names bound once to a value in the file (module level or in a function)."""
    env = {}
    for node in ast.walk(tree):
        if (isinstance(node, ast.Assign) and len(node.targets) == 1
                and isinstance(node.targets[0], ast.Name)):
            env[node.targets[0].id] = value(node.value, env)
    return env


def main(path):
    tree = ast.parse(open(path).read(), path)
    env = bindings(tree)
    imports = sorted({n.module for n in ast.walk(tree) if isinstance(n, ast.ImportFrom)}
                     | {a.name for n in ast.walk(tree) if isinstance(n, ast.Import)
                        for a in n.names})
    args, nodes, functions = {}, [], []
    for node in ast.walk(tree):
        if isinstance(node, ast.FunctionDef):
            functions.append(node.name)
        if not isinstance(node, ast.Call):
            continue
        name = ast.unparse(node.func).split('.')[-1]
        kwargs = {k.arg: value(k.value, env) for k in node.keywords}
        if name == 'DeclareLaunchArgument':
            args[value(node.args[0], env)] = kwargs.get('default_value')
        elif name == 'Node':
            nodes.append(kwargs)
    print(json.dumps({'imports': imports, 'functions': functions,
                      'arguments': args, 'nodes': nodes}))


if __name__ == '__main__':
    main(sys.argv[1])
