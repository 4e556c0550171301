"""MoorDyn's Python API on moorsim: ``import moorsim.moordyn as moordyn`` in a script written for
MoorDyn's ``moordyn`` package runs it on moorsim (docs/migration.md lists every function).

The functions have MoorDyn's names, arguments and return shapes and call moorsim's MoorDyn drop-in
library (libmoorsim_moordyn, the C API of MoorDyn2.h) through ctypes, so a Python script and a C
program driving the same deck get the same numbers::

    import moorsim.moordyn as moordyn

    system = moordyn.Create("lines.txt")
    x = [c for p in range(1, moordyn.GetNumberPoints(system) + 1)
         if moordyn.GetPointType(moordyn.GetPoint(system, p)) == moordyn.POINT_TYPE_COUPLED
         for c in moordyn.GetPointPos(moordyn.GetPoint(system, p))]
    moordyn.Init(system, x, [0.0] * len(x))
    forces = moordyn.Step(system, x, [0.0] * len(x), 0.0, 0.01)
    moordyn.GetLineFairTen(moordyn.GetLine(system, 1))
    moordyn.Close(system)

Errors: functions that return a status in MoorDyn return MoorDyn's code here too (0 on success,
ERRCODE_NON_IMPLEMENTED for what moorsim lacks); functions that return values raise instead:
moorsim.InputError for a bad argument or index, moorsim.SolverError when the state became
non-finite, NotImplementedError for what moorsim lacks, each with the library's message.

The library is found through MOORSIM_MOORDYN_LIBRARY (a path), then beside this package, in the
build tree (bindings/moordyn), then on the system's library path.
"""

import ctypes
import ctypes.util
import os
from pathlib import Path

from .errors import Error, InputError, SolverError

LEVEL_NONE = 4096
LEVEL_ERR = 3
LEVEL_WRN = 2
LEVEL_MSG = 1
LEVEL_DBG = 0

ERRCODE_SUCCESS = 0
ERRCODE_INVALID_INPUT_FILE = -1
ERRCODE_INVALID_OUTPUT_FILE = -2
ERRCODE_INVALID_INPUT = -3
ERRCODE_NAN_ERROR = -4
ERRCODE_MEM_ERROR = -5
ERRCODE_INVALID_VALUE = -6
ERRCODE_NON_IMPLEMENTED = -7
ERRCODE_UNHANDLED_ERROR = -255

BODY_TYPE_COUPLED = POINT_TYPE_COUPLED = -1
BODY_TYPE_FREE = POINT_TYPE_FREE = 0
BODY_TYPE_FIXED = POINT_TYPE_FIXED = 1
ROD_TYPE_COUPLED = -2
ROD_TYPE_CPLDPIN = -1
ROD_TYPE_FREE = 0
ROD_TYPE_PINNED = 1
ROD_TYPE_FIXED = 2

ENDPOINT_A = ENDPOINT_BOTTOM = 0
ENDPOINT_B = ENDPOINT_TOP = 1

_double = ctypes.c_double
_uint = ctypes.c_uint
_p = ctypes.c_void_p


def _candidates():
    """Where the drop-in library may be, in the order tried."""
    if os.environ.get("MOORSIM_MOORDYN_LIBRARY"):
        yield os.environ["MOORSIM_MOORDYN_LIBRARY"]
    here = Path(__file__).resolve().parent
    yield str(here / "libmoorsim_moordyn.so")
    yield str(here.parents[1] / "moordyn" / "libmoorsim_moordyn.so")  # build/<type>/bindings
    found = ctypes.util.find_library("moorsim_moordyn")
    if found:
        yield found


def _load():
    tried = []
    for path in _candidates():
        if os.path.sep in path and not os.path.exists(path):
            tried.append(path)
            continue
        try:
            return ctypes.CDLL(path)
        except OSError as error:
            tried.append(f"{path} ({error})")
    raise ImportError(
        "moorsim.moordyn: the library libmoorsim_moordyn was not found (set MOORSIM_MOORDYN_LIBRARY "
        "to its path); tried: " + ", ".join(tried)
    )


_lib = _load()


def _declare(name, restype, *argtypes):
    function = getattr(_lib, name)
    function.restype = restype
    function.argtypes = list(argtypes)
    return function


_lib.moorsim_moordyn_last_error.restype = ctypes.c_char_p
_lib.moorsim_moordyn_last_error.argtypes = []


def _message():
    return _lib.moorsim_moordyn_last_error().decode("utf-8", "replace")


def _raise(code):
    """Raises the exception for a MoorDyn code, with the library's message."""
    message = _message()
    if code == ERRCODE_NON_IMPLEMENTED:
        raise NotImplementedError(message)
    if code == ERRCODE_NAN_ERROR:
        raise SolverError(message)
    if code in (ERRCODE_INVALID_VALUE, ERRCODE_INVALID_INPUT, ERRCODE_INVALID_INPUT_FILE):
        raise InputError(message)
    raise Error(f"{message} (MoorDyn code {code})")


def _check(code):
    if code != ERRCODE_SUCCESS:
        _raise(code)


class _Handle:
    """A handle of the library (system, line, point); `owner` keeps the system alive."""

    __slots__ = ("_ptr", "_owner", "_kind")

    def __init__(self, ptr, owner, kind):
        self._ptr = ptr
        self._owner = owner
        self._kind = kind

    @property
    def ptr(self):
        if self._owner is not None and self._owner._ptr is None:
            raise InputError(f"the {self._kind}'s system was closed (moordyn.Close)")
        if self._ptr is None:
            raise InputError(f"the {self._kind} was closed (moordyn.Close)")
        return self._ptr

    def __repr__(self):
        return f"<moorsim.moordyn {self._kind}>"


def _ptr(instance):
    """The C pointer of a handle; None passes a NULL (the library answers with its error)."""
    return None if instance is None else instance.ptr


def _doubles(values, n, name):
    values = [float(v) for v in values]
    if len(values) != n:
        raise InputError(f"{name} has {len(values)} values, the system has {n} coupled DOFs")
    return (_double * max(n, 1))(*values)


def _vector(getter, handle, *args, n=3):
    out = (_double * n)()
    _check(getter(_ptr(handle), *args, out))
    return tuple(out)


# ---- MoorDyn2.h -----------------------------------------------------------------------------

_create = _declare("MoorDyn_Create", _p, ctypes.c_char_p)
_close = _declare("MoorDyn_Close", ctypes.c_int, _p)
_ncoupled = _declare("MoorDyn_NCoupledDOF", ctypes.c_int, _p, ctypes.POINTER(_uint))
_verbosity = _declare("MoorDyn_SetVerbosity", ctypes.c_int, _p, ctypes.c_int)
_logfile = _declare("MoorDyn_SetLogFile", ctypes.c_int, _p, ctypes.c_char_p)
_loglevel = _declare("MoorDyn_SetLogLevel", ctypes.c_int, _p, ctypes.c_int)
_log = _declare("MoorDyn_Log", ctypes.c_int, _p, ctypes.c_int, ctypes.c_char_p)
_init = _declare("MoorDyn_Init", ctypes.c_int, _p, _p, _p)
_init_noic = _declare("MoorDyn_Init_NoIC", ctypes.c_int, _p, _p, _p)
_step = _declare(
    "MoorDyn_Step", ctypes.c_int, _p, _p, _p, _p, ctypes.POINTER(_double), ctypes.POINTER(_double)
)
_count = {
    name: _declare(f"MoorDyn_GetNumber{name}", ctypes.c_int, _p, ctypes.POINTER(_uint))
    for name in ("Bodies", "Rods", "Points", "Lines")
}
_object = {
    name: _declare(f"MoorDyn_Get{name}", _p, _p, _uint) for name in ("Body", "Rod", "Point", "Line")
}
_fasttens = _declare(
    "MoorDyn_GetFASTtens", ctypes.c_int, _p, ctypes.POINTER(ctypes.c_int), _p, _p, _p, _p
)
_getdt = _declare("MoorDyn_GetDt", ctypes.c_int, _p, ctypes.POINTER(_double))
_setdt = _declare("MoorDyn_SetDt", ctypes.c_int, _p, _double)
_serialize = _declare(
    "MoorDyn_Serialize", ctypes.c_int, _p, ctypes.POINTER(ctypes.c_size_t), _p
)
_deserialize = _declare("MoorDyn_Deserialize", ctypes.c_int, _p, _p)
_save = _declare("MoorDyn_Save", ctypes.c_int, _p, ctypes.c_char_p)
_load_state = _declare("MoorDyn_Load", ctypes.c_int, _p, ctypes.c_char_p)
_savevtk = _declare("MoorDyn_SaveVTK", ctypes.c_int, _p, ctypes.c_char_p)
_extwave_init = _declare("MoorDyn_ExternalWaveKinInit", ctypes.c_int, _p, ctypes.POINTER(_uint))
_extwave_coords = _declare("MoorDyn_ExternalWaveKinGetCoordinates", ctypes.c_int, _p, _p)
_extwave_set = _declare("MoorDyn_ExternalWaveKinSet", ctypes.c_int, _p, _p, _p, _double)


def _encode(path):
    return os.fsencode(str(path))


def Create(filepath=""):
    """Reads a MoorDyn deck ("": Mooring/lines.txt) into a new system. Raises InputError."""
    ptr = _create(_encode(filepath) if filepath else None)
    if not ptr:
        raise InputError(_message())
    return _Handle(ptr, None, "system")


def NCoupledDOF(instance):
    """The number of coupled degrees of freedom (6 per coupled body or rod, 3 per pinned one or
    coupled point)."""
    n = _uint()
    _check(_ncoupled(_ptr(instance), ctypes.byref(n)))
    return n.value


def SetVerbosity(instance, verbosity):
    """The terminal's message level (LEVEL_*); returns 0 or an error code."""
    return _verbosity(_ptr(instance), int(verbosity))


def SetLogFile(instance, filepath):
    """Writes messages to a log file; returns 0 or an error code."""
    return _logfile(_ptr(instance), _encode(filepath))


def SetLogLevel(instance, verbosity):
    """The log file's message level; returns 0 or an error code."""
    return _loglevel(_ptr(instance), int(verbosity))


def Log(instance, level, msg):
    """Logs a message at a level; returns 0 or an error code."""
    return _log(_ptr(instance), int(level), str(msg).encode())


def _init_with(function, instance, x, v):
    n = NCoupledDOF(instance)
    return function(_ptr(instance), _doubles(x, n, "x"), _doubles(v, n, "v"))


def Init(instance, x, v):
    """Initial condition with the coupled objects at x moving at v (MoorDyn's layout: 6 per coupled
    body or rod, x, y, z and the angles a, b, c of R = Rx(a) Ry(b) Rz(c), their rates the velocity
    and angular velocity; 3 per pinned one or coupled point); returns 0 or an error code."""
    return _init_with(_init, instance, x, v)


def Init_NoIC(instance, x, v):
    """Init without the initial condition, before Load(); returns 0 or an error code."""
    return _init_with(_init_noic, instance, x, v)


def Step(instance, x, v, t, dt):
    """Advances from t by dt with the coupled objects at x moving at v (Init's layout); returns the
    loads on them at t + dt (a list in the same layout: force, then the moment of a body or rod).
    Raises on failure."""
    n = NCoupledDOF(instance)
    forces = (_double * max(n, 1))()
    tt, dtt = _double(t), _double(dt)
    _check(
        _step(
            _ptr(instance),
            _doubles(x, n, "x"),
            _doubles(v, n, "v"),
            forces,
            ctypes.byref(tt),
            ctypes.byref(dtt),
        )
    )
    return list(forces)[:n]


def Close(instance):
    """Releases the system; its lines and points become unusable. Returns 0."""
    code = _close(instance._ptr)
    instance._ptr = None
    return code


def GetWaves(instance):
    """None: moorsim's sea state (the deck's WAVES settings) has no MoorDyn waves handle."""
    return None


def GetSeafloor(instance):
    """None: moorsim has no 3D seafloor here."""
    return None


def ExternalWaveKinInit(instance):
    """Not in moorsim (it computes the deck's sea state at the nodes itself and takes no external
    kinematics): returns ERRCODE_NON_IMPLEMENTED."""
    n = _uint()
    return _extwave_init(_ptr(instance), ctypes.byref(n))


def ExternalWaveKinGetN(instance):
    """Not in moorsim (see ExternalWaveKinInit): returns ERRCODE_NON_IMPLEMENTED."""
    return ExternalWaveKinInit(instance)


def GetWaveKinCoordinates(instance):
    """Not in moorsim (see ExternalWaveKinInit): raises NotImplementedError."""
    _check(_extwave_coords(_ptr(instance), (_double * 3)()))


def SetWaveKin(instance, u, a, t):
    """Not in moorsim (see ExternalWaveKinInit): returns ERRCODE_NON_IMPLEMENTED."""
    return _extwave_set(_ptr(instance), (_double * 3)(), (_double * 3)(), float(t))


def _number(kind, instance):
    n = _uint()
    _check(_count[kind](_ptr(instance), ctypes.byref(n)))
    return n.value


def _get(kind, instance, i):
    ptr = _object[kind](_ptr(instance), int(i))
    if not ptr:
        raise InputError(_message())
    return _Handle(ptr, instance, kind.lower())


def GetNumberBodies(instance):
    """The number of bodies."""
    return _number("Bodies", instance)


def GetBody(instance, body):
    """A body, numbered from 1 in deck order."""
    return _get("Body", instance, body)


def GetNumberRods(instance):
    """The number of rods."""
    return _number("Rods", instance)


def GetRod(instance, rod):
    """A rod, numbered from 1 in deck order."""
    return _get("Rod", instance, rod)


def GetNumberPoints(instance):
    """The number of points."""
    return _number("Points", instance)


def GetPoint(instance, point):
    """A point, numbered from 1 in deck order."""
    return _get("Point", instance, point)


def GetNumberLines(instance):
    """The number of lines."""
    return _number("Lines", instance)


def GetLine(instance, line):
    """A line, numbered from 1 in deck order."""
    return _get("Line", instance, line)


def GetFASTtens(instance, n_lines):
    """Horizontal and vertical fairlead and anchor tensions of the first n_lines lines: four
    lists (FairHTen, FairVTen, AnchHTen, AnchVTen), N."""
    n = ctypes.c_int(int(n_lines))
    arrays = [(ctypes.c_float * max(n.value, 1))() for _ in range(4)]
    _check(_fasttens(_ptr(instance), ctypes.byref(n), *arrays))
    return tuple(list(a)[: n.value] for a in arrays)


def GetDt(instance):
    """The mooring step dtM, s."""
    dt = _double()
    _check(_getdt(_ptr(instance), ctypes.byref(dt)))
    return dt.value


def SetDt(instance, dt):
    """Sets dtM (from the next Init); returns 0 or an error code."""
    return _setdt(_ptr(instance), float(dt))


def Serialize(instance):
    """The state as bytes, for Deserialize()."""
    size = ctypes.c_size_t()
    _check(_serialize(_ptr(instance), ctypes.byref(size), None))
    words = (ctypes.c_uint64 * (size.value // 8))()
    _check(_serialize(_ptr(instance), None, words))
    return bytes(words)


def Deserialize(instance, data):
    """Restores a state from Serialize()."""
    data = bytes(data)
    words = (ctypes.c_uint64 * max(1, (len(data) + 7) // 8)).from_buffer_copy(
        data + b"\0" * (-len(data) % 8)
    )
    _check(_deserialize(_ptr(instance), words))


def Save(instance, filepath):
    """Saves the state to a file, for Load()."""
    _check(_save(_ptr(instance), _encode(filepath)))


def Load(instance, filepath):
    """Loads a state saved by Save() (after Create() and Init_NoIC())."""
    _check(_load_state(_ptr(instance), _encode(filepath)))


def SaveVTK(instance, filename):
    """Writes the lines as VTK PolyData (.vtp); returns 0 or an error code."""
    return _savevtk(_ptr(instance), _encode(filename))


# ---- Point.h --------------------------------------------------------------------------------

_point_id = _declare("MoorDyn_GetPointID", ctypes.c_int, _p, ctypes.POINTER(ctypes.c_int))
_point_type = _declare("MoorDyn_GetPointType", ctypes.c_int, _p, ctypes.POINTER(ctypes.c_int))
_point_pos = _declare("MoorDyn_GetPointPos", ctypes.c_int, _p, _p)
_point_vel = _declare("MoorDyn_GetPointVel", ctypes.c_int, _p, _p)
_point_force = _declare("MoorDyn_GetPointForce", ctypes.c_int, _p, _p)
_point_m = _declare("MoorDyn_GetPointM", ctypes.c_int, _p, _p)
_point_nattached = _declare("MoorDyn_GetPointNAttached", ctypes.c_int, _p, ctypes.POINTER(_uint))
_point_attached = _declare(
    "MoorDyn_GetPointAttached",
    ctypes.c_int,
    _p,
    _uint,
    ctypes.POINTER(_p),
    ctypes.POINTER(ctypes.c_int),
)
_point_vtk = _declare("MoorDyn_SavePointVTK", ctypes.c_int, _p, ctypes.c_char_p)


def _int(getter, handle):
    value = ctypes.c_int()
    _check(getter(_ptr(handle), ctypes.byref(value)))
    return value.value


def GetPointID(instance):
    """The point's deck identifier."""
    return _int(_point_id, instance)


def GetPointType(instance):
    """POINT_TYPE_COUPLED, POINT_TYPE_FREE or POINT_TYPE_FIXED."""
    return _int(_point_type, instance)


def GetPointPos(instance):
    """The point's position, m (3 components)."""
    return _vector(_point_pos, instance)


def GetPointVel(instance):
    """The point's velocity, m/s."""
    return _vector(_point_vel, instance)


def GetPointForce(instance):
    """The net force on the point, N."""
    return _vector(_point_force, instance)


def GetPointM(instance):
    """Not in moorsim here: raises NotImplementedError."""
    _vector(_point_m, instance, n=9)


def GetPointNAttached(instance):
    """The number of line ends attached."""
    n = _uint()
    _check(_point_nattached(_ptr(instance), ctypes.byref(n)))
    return n.value


def GetPointAttached(instance, i):
    """The i-th attached line (from 0) and its end there (ENDPOINT_A or ENDPOINT_B)."""
    line, end = _p(), ctypes.c_int()
    _check(_point_attached(_ptr(instance), int(i), ctypes.byref(line), ctypes.byref(end)))
    return _Handle(line.value, instance._owner, "line"), end.value


def SavePointVTK(instance, filename):
    """Writes the point as VTK PolyData (.vtp, a vertex with its net force); returns 0 or an error
    code."""
    return _point_vtk(_ptr(instance), _encode(filename))


# ---- Line.h ---------------------------------------------------------------------------------

_line_id = _declare("MoorDyn_GetLineID", ctypes.c_int, _p, ctypes.POINTER(ctypes.c_int))
_line_n = _declare("MoorDyn_GetLineN", ctypes.c_int, _p, ctypes.POINTER(_uint))
_line_nodes = _declare("MoorDyn_GetLineNumberNodes", ctypes.c_int, _p, ctypes.POINTER(_uint))
_line_ulen = _declare("MoorDyn_GetLineUnstretchedLength", ctypes.c_int, _p, ctypes.POINTER(_double))
_line_node = {
    name: _declare(f"MoorDyn_GetLineNode{name}", ctypes.c_int, _p, _uint, _p)
    for name in (
        "Pos",
        "Vel",
        "Force",
        "Ten",
        "BendStiff",
        "Weight",
        "Drag",
        "FroudeKrilov",
        "SeabedForce",
    )
}
_line_fairten = _declare("MoorDyn_GetLineFairTen", ctypes.c_int, _p, ctypes.POINTER(_double))
_line_maxten = _declare("MoorDyn_GetLineMaxTen", ctypes.c_int, _p, ctypes.POINTER(_double))
_line_setters = {
    "SetLineUnstretchedLength": _declare(
        "MoorDyn_SetLineUnstretchedLength", ctypes.c_int, _p, _double
    ),
    "SetLineUnstretchedLengthVel": _declare(
        "MoorDyn_SetLineUnstretchedLengthVel", ctypes.c_int, _p, _double
    ),
    "SetLineConstantEA": _declare("MoorDyn_SetLineConstantEA", ctypes.c_int, _p, _double),
}
_line_vtk = _declare("MoorDyn_SaveLineVTK", ctypes.c_int, _p, ctypes.c_char_p)


def _double_of(getter, handle):
    value = _double()
    _check(getter(_ptr(handle), ctypes.byref(value)))
    return value.value


def GetLineID(instance):
    """The line's deck identifier."""
    return _int(_line_id, instance)


def GetLineN(instance):
    """The line's number of segments N (N + 1 nodes)."""
    n = _uint()
    _check(_line_n(_ptr(instance), ctypes.byref(n)))
    return n.value


def GetLineNumberNodes(instance):
    """The line's number of nodes, N + 1."""
    n = _uint()
    _check(_line_nodes(_ptr(instance), ctypes.byref(n)))
    return n.value


def GetLineUnstretchedLength(instance):
    """The line's unstretched length, m."""
    return _double_of(_line_ulen, instance)


def SetLineUnstretchedLength(instance, l):
    """Not in moorsim here: returns ERRCODE_NON_IMPLEMENTED."""
    return _line_setters["SetLineUnstretchedLength"](_ptr(instance), float(l))


def SetLineUnstretchedLengthVel(instance, v):
    """Not in moorsim here: returns ERRCODE_NON_IMPLEMENTED."""
    return _line_setters["SetLineUnstretchedLengthVel"](_ptr(instance), float(v))


def SetLineConstantEA(instance, ea):
    """Not in moorsim here: returns ERRCODE_NON_IMPLEMENTED."""
    return _line_setters["SetLineConstantEA"](_ptr(instance), float(ea))


def GetLineNodePos(instance, i):
    """Node i's position (node 0: end A), m."""
    return _vector(_line_node["Pos"], instance, int(i))


def GetLineNodeVel(instance, i):
    """Node i's velocity, m/s."""
    return _vector(_line_node["Vel"], instance, int(i))


def GetLineNodeForce(instance, i):
    """The net force on node i, N."""
    return _vector(_line_node["Force"], instance, int(i))


def GetLineNodeTen(instance, i):
    """The tension vector at node i (the segments' mean, an end segment's at an end), N."""
    return _vector(_line_node["Ten"], instance, int(i))


def GetLineNodeBendStiff(instance, i):
    """Not in moorsim here: raises NotImplementedError."""
    return _vector(_line_node["BendStiff"], instance, int(i))


def GetLineNodeWeight(instance, i):
    """Not in moorsim here: raises NotImplementedError."""
    return _vector(_line_node["Weight"], instance, int(i))


def GetLineNodeDrag(instance, i):
    """Not in moorsim here: raises NotImplementedError."""
    return _vector(_line_node["Drag"], instance, int(i))


def GetLineNodeFroudeKrilov(instance, i):
    """Not in moorsim here: raises NotImplementedError."""
    return _vector(_line_node["FroudeKrilov"], instance, int(i))


def GetLineNodeSeabedForce(instance, i):
    """Not in moorsim here: raises NotImplementedError."""
    return _vector(_line_node["SeabedForce"], instance, int(i))


def GetLineFairTen(instance):
    """The tension at end B (the fairlead), N."""
    return _double_of(_line_fairten, instance)


def GetLineMaxTen(instance):
    """The largest node tension of the line, N."""
    return _double_of(_line_maxten, instance)


def SaveLineVTK(instance, filename):
    """Writes the line as VTK PolyData (.vtp); returns 0 or an error code."""
    return _line_vtk(_ptr(instance), _encode(filename))


# ---- Rod.h ----------------------------------------------------------------------------------

_rod_id = _declare("MoorDyn_GetRodID", ctypes.c_int, _p, ctypes.POINTER(ctypes.c_int))
_rod_type = _declare("MoorDyn_GetRodType", ctypes.c_int, _p, ctypes.POINTER(ctypes.c_int))
_rod_force = _declare("MoorDyn_GetRodForce", ctypes.c_int, _p, _p)
_rod_m = _declare("MoorDyn_GetRodM", ctypes.c_int, _p, _p)
_rod_n = _declare("MoorDyn_GetRodN", ctypes.c_int, _p, ctypes.POINTER(_uint))
_rod_nodes = _declare("MoorDyn_GetRodNumberNodes", ctypes.c_int, _p, ctypes.POINTER(_uint))
_rod_node_pos = _declare("MoorDyn_GetRodNodePos", ctypes.c_int, _p, _uint, _p)
_rod_node_vel = _declare("MoorDyn_GetRodNodeVel", ctypes.c_int, _p, _uint, _p)
_rod_vtk = _declare("MoorDyn_SaveRodVTK", ctypes.c_int, _p, ctypes.c_char_p)


def _matrix6(getter, handle):
    out = (_double * 36)()
    _check(getter(_ptr(handle), out))
    return tuple(tuple(out[6 * i : 6 * i + 6]) for i in range(6))


def _unsigned(getter, handle):
    n = _uint()
    _check(getter(_ptr(handle), ctypes.byref(n)))
    return n.value


def GetRodID(instance):
    """The rod's deck identifier."""
    return _int(_rod_id, instance)


def GetRodType(instance):
    """ROD_TYPE_COUPLED, ROD_TYPE_CPLDPIN, ROD_TYPE_FREE, ROD_TYPE_PINNED or ROD_TYPE_FIXED."""
    return _int(_rod_type, instance)


def GetRodForce(instance):
    """The net force and moment on the rod about end A, N and N m (6 components)."""
    return _vector(_rod_force, instance, n=6)


def GetRodM(instance):
    """The rod's 6x6 mass matrix about end A (6 rows of 6)."""
    return _matrix6(_rod_m, instance)


def GetRodN(instance):
    """The rod's number of segments N (N + 1 nodes)."""
    return _unsigned(_rod_n, instance)


def GetRodNumberNodes(instance):
    """The rod's number of nodes, N + 1."""
    return _unsigned(_rod_nodes, instance)


def GetRodNodePos(instance, i):
    """Node i's position (node 0: end A), m."""
    return _vector(_rod_node_pos, instance, int(i))


def GetRodNodeVel(instance, i):
    """Node i's velocity, m/s."""
    return _vector(_rod_node_vel, instance, int(i))


def SaveRodVTK(instance, filename):
    """Writes the rod as VTK PolyData (.vtp); returns 0 or an error code."""
    return _rod_vtk(_ptr(instance), _encode(filename))


# ---- Body.h ---------------------------------------------------------------------------------

_body_id = _declare("MoorDyn_GetBodyID", ctypes.c_int, _p, ctypes.POINTER(ctypes.c_int))
_body_type = _declare("MoorDyn_GetBodyType", ctypes.c_int, _p, ctypes.POINTER(ctypes.c_int))
_body_state = _declare("MoorDyn_GetBodyState", ctypes.c_int, _p, _p, _p)
_body_vector = {
    name: _declare(f"MoorDyn_GetBody{name}", ctypes.c_int, _p, _p)
    for name in ("Pos", "Angle", "Vel", "AngVel", "Force")
}
_body_m = _declare("MoorDyn_GetBodyM", ctypes.c_int, _p, _p)
_body_vtk = _declare("MoorDyn_SaveBodyVTK", ctypes.c_int, _p, ctypes.c_char_p)
_body_use_vtk = _declare("MoorDyn_UseBodyVTK", ctypes.c_int, _p, ctypes.c_char_p)


def GetBodyID(instance):
    """The body's deck identifier."""
    return _int(_body_id, instance)


def GetBodyType(instance):
    """BODY_TYPE_COUPLED, BODY_TYPE_FREE or BODY_TYPE_FIXED (2 for a pinned body)."""
    return _int(_body_type, instance)


def GetBodyState(instance):
    """The body's pose (x, y, z, and the angles a, b, c of R = Rx(a) Ry(b) Rz(c)) and velocity
    (linear, angular): two tuples of 6."""
    r, rd = (_double * 6)(), (_double * 6)()
    _check(_body_state(_ptr(instance), r, rd))
    return tuple(r), tuple(rd)


def GetBodyPos(instance):
    """The body's reference point, m."""
    return _vector(_body_vector["Pos"], instance)


def GetBodyAngle(instance):
    """The body's angles a, b, c (R = Rx(a) Ry(b) Rz(c)), rad."""
    return _vector(_body_vector["Angle"], instance)


def GetBodyVel(instance):
    """The body's velocity, m/s."""
    return _vector(_body_vector["Vel"], instance)


def GetBodyAngVel(instance):
    """The body's angular velocity, rad/s."""
    return _vector(_body_vector["AngVel"], instance)


def GetBodyForce(instance):
    """The net force and moment on the body about its reference point, N and N m (6)."""
    return _vector(_body_vector["Force"], instance, n=6)


def GetBodyM(instance):
    """The body's 6x6 mass matrix about its reference point with everything attached (6 rows of
    6)."""
    return _matrix6(_body_m, instance)


def SaveBodyVTK(instance, filename):
    """Writes the body as VTK PolyData (.vtp, its three unit axes from the reference point);
    returns 0 or an error code."""
    return _body_vtk(_ptr(instance), _encode(filename))


def UseBodyVTK(instance, filename):
    """Not in moorsim here: returns ERRCODE_NON_IMPLEMENTED."""
    return _body_use_vtk(_ptr(instance), _encode(filename))
