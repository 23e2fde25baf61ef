"""The type stubs the build writes next to the extension: valid Python, the whole API."""

import ast
import inspect
import os

import centric
from centric import _centric


def stub_text():
    with open(os.path.join(os.path.dirname(_centric.__file__), "_centric.pyi"), encoding="utf-8") as f:
        return f.read()


def test_the_stubs_parse_and_name_every_public_class_and_function():
    tree = ast.parse(stub_text())
    stubbed = {node.name for node in tree.body if isinstance(node, (ast.ClassDef, ast.FunctionDef))}
    public = {n for n, v in vars(_centric).items() if not n.startswith("_") and (inspect.isclass(v) or callable(v))}
    assert public - stubbed == set()
    assert os.path.exists(os.path.join(os.path.dirname(centric.__file__), "py.typed"))


def test_the_stubs_carry_types_and_bases():
    text = stub_text()
    assert "def lin(target: CommandableObject, offset: Pose = ...) -> MotionGoal: ..." in text
    assert "    def wait(self, timeout: Optional[float] = ...) -> Optional[CommandStatus]: ..." in text
    assert "class SimControl(RobotControl):" in text
    assert "class CommandStateError(InvalidState): ..." in text
    assert "class PhysicsControl(RobotControl):" in text
    assert "    def on_cycle(self, callback: Callable[..., Any], command: Command = ...) -> int: ..." in text
    assert "class CommandFailed(Error):\n    cause: Optional[BaseException]\n" in text
