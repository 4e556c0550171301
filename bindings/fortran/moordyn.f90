! moorsim's mirror of MoorDyn's Fortran module `moordyn` (MD_* functions over the C API of
! MoorDyn2.h), bound to moorsim's MoorDyn drop-in (libmoorsim_moordyn; docs/migration.md). The
! names, arguments and codes are those of MoorDyn's module for the functions of systems, lines,
! points, rods and bodies; a program written against MoorDyn's module builds against this one
! unchanged. Handles are type(c_ptr); arrays are passed as assumed-shape real(c_double) arrays (3
! per coupled point, 6 for a body's or rod's pose or load, 36 for a mass matrix, whose C rows are
! Fortran columns: the same for the symmetric mass matrices). The FAST tensions are real(c_float),
! as the C function writes them.
module moordyn
  use, intrinsic :: iso_c_binding, only: c_char, c_null_char, c_int, c_double, c_float, c_ptr, &
                                         c_loc, c_size_t, c_int64_t
  implicit none
  private

  ! Return codes (MoorDynAPI.h); MD_SUCESS is MoorDyn's own spelling.
  integer, parameter, public :: MD_SUCESS = 0, MD_SUCCESS = 0
  integer, parameter, public :: MD_INVALID_INPUT_FILE = -1, MD_INVALID_OUTPUT_FILE = -2
  integer, parameter, public :: MD_INVALID_INPUT = -3, MD_NAN_ERROR = -4, MD_MEM_ERROR = -5
  integer, parameter, public :: MD_INVALID_VALUE = -6, MD_NON_IMPLEMENTED = -7
  integer, parameter, public :: MD_UNHANDLED_ERROR = -255
  ! Message levels.
  integer, parameter, public :: MD_ERR_LEVEL = 3, MD_WRN_LEVEL = 2, MD_MSG_LEVEL = 1
  integer, parameter, public :: MD_DBG_LEVEL = 0, MD_NO_OUTPUT = 4096

  public :: MD_Create, MD_NCoupledDOF, MD_SetVerbosity, MD_SetLogFile, MD_SetLogLevel, MD_Log, &
            MD_Init, MD_Init_NoIC, MD_Step, MD_Close, MD_GetNumberBodies, MD_GetNumberRods, &
            MD_GetNumberPoints, MD_GetPoint, MD_GetNumberLines, MD_GetLine, MD_GetFASTtens, &
            MD_GetDt, MD_SetDt, MD_Serialize, MD_Deserialize, MD_Save, MD_Load, &
            MD_GetPointID, MD_GetPointType, MD_GetPointPos, MD_GetPointVel, MD_GetPointForce, &
            MD_GetPointNAttached, MD_GetLineID, MD_GetLineN, MD_GetLineNumberNodes, &
            MD_GetLineUnstretchedLength, MD_GetLineNodePos, MD_GetLineNodeVel, &
            MD_GetLineNodeForce, MD_GetLineNodeTen, MD_GetLineFairTen, MD_GetLineMaxTen, &
            MD_GetBody, MD_GetBodyID, MD_GetBodyType, MD_GetBodyState, MD_GetBodyPos, &
            MD_GetBodyAngle, MD_GetBodyVel, MD_GetBodyAngVel, MD_GetBodyForce, MD_GetBodyM, &
            MD_GetRod, MD_GetRodID, MD_GetRodType, MD_GetRodN, MD_GetRodNumberNodes, &
            MD_GetRodNodePos, MD_GetRodNodeVel, MD_GetRodForce, MD_GetRodM, MD_GetWaves, &
            MD_ExternalWaveKinInit, MD_ExternalWaveKinGetN, MD_ExternalWaveKinGetCoordinates, &
            MD_ExternalWaveKinSet, MD_GetLineNodeCurv, MD_SaveVTK, MD_SaveLineVTK, MD_SaveRodVTK, &
            MD_SavePointVTK, MD_SaveBodyVTK

  interface
    type(c_ptr) function c_create(f) bind(c, name='MoorDyn_Create')
      import :: c_char, c_ptr
      character(kind=c_char), intent(in) :: f(*)
    end function c_create

    integer(c_int) function MD_NCoupledDOF(instance, n) bind(c, name='MoorDyn_NCoupledDOF')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_NCoupledDOF

    integer(c_int) function MD_SetVerbosity(instance, n) bind(c, name='MoorDyn_SetVerbosity')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
    end function MD_SetVerbosity

    integer(c_int) function c_set_log_file(instance, f) bind(c, name='MoorDyn_SetLogFile')
      import :: c_ptr, c_char, c_int
      type(c_ptr), value, intent(in) :: instance
      character(kind=c_char), intent(in) :: f(*)
    end function c_set_log_file

    integer(c_int) function MD_SetLogLevel(instance, n) bind(c, name='MoorDyn_SetLogLevel')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
    end function MD_SetLogLevel

    integer(c_int) function c_log(instance, n, f) bind(c, name='MoorDyn_Log')
      import :: c_ptr, c_int, c_char
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
      character(kind=c_char), intent(in) :: f(*)
    end function c_log

    integer(c_int) function c_init(instance, x, xd) bind(c, name='MoorDyn_Init')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, x, xd
    end function c_init

    integer(c_int) function c_init_noic(instance, x, xd) bind(c, name='MoorDyn_Init_NoIC')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, x, xd
    end function c_init_noic

    integer(c_int) function c_step(instance, x, xd, f, t, dt) bind(c, name='MoorDyn_Step')
      import :: c_ptr, c_double, c_int
      type(c_ptr), value, intent(in) :: instance, x, xd, f
      real(c_double), intent(inout) :: t, dt
    end function c_step

    integer(c_int) function MD_Close(instance) bind(c, name='MoorDyn_Close')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
    end function MD_Close

    integer(c_int) function MD_GetNumberBodies(instance, n) bind(c, name='MoorDyn_GetNumberBodies')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetNumberBodies

    integer(c_int) function MD_GetNumberRods(instance, n) bind(c, name='MoorDyn_GetNumberRods')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetNumberRods

    integer(c_int) function MD_GetNumberPoints(instance, n) bind(c, name='MoorDyn_GetNumberPoints')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetNumberPoints

    type(c_ptr) function MD_GetPoint(instance, n) bind(c, name='MoorDyn_GetPoint')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
    end function MD_GetPoint

    integer(c_int) function MD_GetNumberLines(instance, n) bind(c, name='MoorDyn_GetNumberLines')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetNumberLines

    type(c_ptr) function MD_GetLine(instance, n) bind(c, name='MoorDyn_GetLine')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
    end function MD_GetLine

    integer(c_int) function c_fast_tens(instance, n, fht, fvt, aht, avt) &
        bind(c, name='MoorDyn_GetFASTtens')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(in) :: n
      type(c_ptr), value, intent(in) :: fht, fvt, aht, avt
    end function c_fast_tens

    integer(c_int) function MD_GetDt(instance, dt) bind(c, name='MoorDyn_GetDt')
      import :: c_ptr, c_double, c_int
      type(c_ptr), value, intent(in) :: instance
      real(c_double), intent(out) :: dt
    end function MD_GetDt

    integer(c_int) function MD_SetDt(instance, dt) bind(c, name='MoorDyn_SetDt')
      import :: c_ptr, c_double, c_int
      type(c_ptr), value, intent(in) :: instance
      real(c_double), value, intent(in) :: dt
    end function MD_SetDt

    integer(c_int) function c_serialize(instance, data_size, data) bind(c, name='MoorDyn_Serialize')
      import :: c_ptr, c_size_t, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_size_t), intent(inout) :: data_size
      type(c_ptr), value, intent(in) :: data
    end function c_serialize

    integer(c_int) function c_deserialize(instance, data) bind(c, name='MoorDyn_Deserialize')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, data
    end function c_deserialize

    integer(c_int) function c_save(instance, f) bind(c, name='MoorDyn_Save')
      import :: c_ptr, c_char, c_int
      type(c_ptr), value, intent(in) :: instance
      character(kind=c_char), intent(in) :: f(*)
    end function c_save

    integer(c_int) function c_load(instance, f) bind(c, name='MoorDyn_Load')
      import :: c_ptr, c_char, c_int
      type(c_ptr), value, intent(in) :: instance
      character(kind=c_char), intent(in) :: f(*)
    end function c_load

    integer(c_int) function MD_GetPointID(instance, n) bind(c, name='MoorDyn_GetPointID')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetPointID

    integer(c_int) function MD_GetPointType(instance, n) bind(c, name='MoorDyn_GetPointType')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetPointType

    integer(c_int) function c_point_vector(instance, r) bind(c, name='MoorDyn_GetPointPos')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_point_vector

    integer(c_int) function c_point_vel(instance, r) bind(c, name='MoorDyn_GetPointVel')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_point_vel

    integer(c_int) function c_point_force(instance, r) bind(c, name='MoorDyn_GetPointForce')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_point_force

    integer(c_int) function MD_GetPointNAttached(instance, n) &
        bind(c, name='MoorDyn_GetPointNAttached')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetPointNAttached

    integer(c_int) function MD_GetLineID(instance, n) bind(c, name='MoorDyn_GetLineID')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetLineID

    integer(c_int) function MD_GetLineN(instance, n) bind(c, name='MoorDyn_GetLineN')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetLineN

    integer(c_int) function MD_GetLineNumberNodes(instance, n) &
        bind(c, name='MoorDyn_GetLineNumberNodes')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetLineNumberNodes

    integer(c_int) function MD_GetLineUnstretchedLength(instance, l) &
        bind(c, name='MoorDyn_GetLineUnstretchedLength')
      import :: c_ptr, c_double, c_int
      type(c_ptr), value, intent(in) :: instance
      real(c_double), intent(out) :: l
    end function MD_GetLineUnstretchedLength

    integer(c_int) function c_line_node_pos(instance, n, r) bind(c, name='MoorDyn_GetLineNodePos')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
      type(c_ptr), value, intent(in) :: r
    end function c_line_node_pos

    integer(c_int) function c_line_node_vel(instance, n, r) bind(c, name='MoorDyn_GetLineNodeVel')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
      type(c_ptr), value, intent(in) :: r
    end function c_line_node_vel

    integer(c_int) function c_line_node_force(instance, n, r) &
        bind(c, name='MoorDyn_GetLineNodeForce')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
      type(c_ptr), value, intent(in) :: r
    end function c_line_node_force

    integer(c_int) function c_line_node_ten(instance, n, r) bind(c, name='MoorDyn_GetLineNodeTen')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
      type(c_ptr), value, intent(in) :: r
    end function c_line_node_ten

    type(c_ptr) function MD_GetBody(instance, n) bind(c, name='MoorDyn_GetBody')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
    end function MD_GetBody

    integer(c_int) function MD_GetBodyID(instance, n) bind(c, name='MoorDyn_GetBodyID')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetBodyID

    integer(c_int) function MD_GetBodyType(instance, n) bind(c, name='MoorDyn_GetBodyType')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetBodyType

    integer(c_int) function c_body_state(instance, r, rd) bind(c, name='MoorDyn_GetBodyState')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r, rd
    end function c_body_state

    integer(c_int) function c_body_pos(instance, r) bind(c, name='MoorDyn_GetBodyPos')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_body_pos

    integer(c_int) function c_body_angle(instance, r) bind(c, name='MoorDyn_GetBodyAngle')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_body_angle

    integer(c_int) function c_body_vel(instance, r) bind(c, name='MoorDyn_GetBodyVel')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_body_vel

    integer(c_int) function c_body_angvel(instance, r) bind(c, name='MoorDyn_GetBodyAngVel')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_body_angvel

    integer(c_int) function c_body_force(instance, r) bind(c, name='MoorDyn_GetBodyForce')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_body_force

    integer(c_int) function c_body_m(instance, m) bind(c, name='MoorDyn_GetBodyM')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, m
    end function c_body_m

    type(c_ptr) function MD_GetRod(instance, n) bind(c, name='MoorDyn_GetRod')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
    end function MD_GetRod

    integer(c_int) function MD_GetRodID(instance, n) bind(c, name='MoorDyn_GetRodID')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetRodID

    integer(c_int) function MD_GetRodType(instance, n) bind(c, name='MoorDyn_GetRodType')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetRodType

    integer(c_int) function MD_GetRodN(instance, n) bind(c, name='MoorDyn_GetRodN')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetRodN

    integer(c_int) function MD_GetRodNumberNodes(instance, n) &
        bind(c, name='MoorDyn_GetRodNumberNodes')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_GetRodNumberNodes

    integer(c_int) function c_rod_node_pos(instance, n, r) bind(c, name='MoorDyn_GetRodNodePos')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
      type(c_ptr), value, intent(in) :: r
    end function c_rod_node_pos

    integer(c_int) function c_rod_node_vel(instance, n, r) bind(c, name='MoorDyn_GetRodNodeVel')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
      type(c_ptr), value, intent(in) :: r
    end function c_rod_node_vel

    integer(c_int) function c_rod_force(instance, r) bind(c, name='MoorDyn_GetRodForce')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_rod_force

    integer(c_int) function c_rod_m(instance, m) bind(c, name='MoorDyn_GetRodM')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, m
    end function c_rod_m

    integer(c_int) function MD_GetLineFairTen(instance, t) bind(c, name='MoorDyn_GetLineFairTen')
      import :: c_ptr, c_double, c_int
      type(c_ptr), value, intent(in) :: instance
      real(c_double), intent(out) :: t
    end function MD_GetLineFairTen

    integer(c_int) function MD_GetLineMaxTen(instance, t) bind(c, name='MoorDyn_GetLineMaxTen')
      import :: c_ptr, c_double, c_int
      type(c_ptr), value, intent(in) :: instance
      real(c_double), intent(out) :: t
    end function MD_GetLineMaxTen

    ! Waves: moorsim takes no external kinematics (MD_NON_IMPLEMENTED; the Init and GetN give 0).
    type(c_ptr) function MD_GetWaves(instance) bind(c, name='MoorDyn_GetWaves')
      import :: c_ptr
      type(c_ptr), value, intent(in) :: instance
    end function MD_GetWaves

    integer(c_int) function MD_ExternalWaveKinInit(instance, n) &
        bind(c, name='MoorDyn_ExternalWaveKinInit')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_ExternalWaveKinInit

    integer(c_int) function MD_ExternalWaveKinGetN(instance, n) &
        bind(c, name='MoorDyn_ExternalWaveKinGetN')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), intent(out) :: n
    end function MD_ExternalWaveKinGetN

    integer(c_int) function c_wave_coordinates(instance, r) &
        bind(c, name='MoorDyn_ExternalWaveKinGetCoordinates')
      import :: c_ptr, c_int
      type(c_ptr), value, intent(in) :: instance, r
    end function c_wave_coordinates

    integer(c_int) function c_wave_set(instance, u, ud, t) bind(c, name='MoorDyn_ExternalWaveKinSet')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value, intent(in) :: instance, u, ud
      real(c_double), value, intent(in) :: t
    end function c_wave_set

    integer(c_int) function MD_GetLineNodeCurv(instance, n, c) bind(c, name='MoorDyn_GetLineNodeCurv')
      import :: c_ptr, c_int, c_double
      type(c_ptr), value, intent(in) :: instance
      integer(c_int), value, intent(in) :: n
      real(c_double), intent(out) :: c
    end function MD_GetLineNodeCurv

    ! VTK snapshots (.vtp) of the system's lines, a line, a rod, a point, a body.
    integer(c_int) function c_save_vtk(instance, f) bind(c, name='MoorDyn_SaveVTK')
      import :: c_ptr, c_char, c_int
      type(c_ptr), value, intent(in) :: instance
      character(kind=c_char), intent(in) :: f(*)
    end function c_save_vtk

    integer(c_int) function c_save_line_vtk(instance, f) bind(c, name='MoorDyn_SaveLineVTK')
      import :: c_ptr, c_char, c_int
      type(c_ptr), value, intent(in) :: instance
      character(kind=c_char), intent(in) :: f(*)
    end function c_save_line_vtk

    integer(c_int) function c_save_rod_vtk(instance, f) bind(c, name='MoorDyn_SaveRodVTK')
      import :: c_ptr, c_char, c_int
      type(c_ptr), value, intent(in) :: instance
      character(kind=c_char), intent(in) :: f(*)
    end function c_save_rod_vtk

    integer(c_int) function c_save_point_vtk(instance, f) bind(c, name='MoorDyn_SavePointVTK')
      import :: c_ptr, c_char, c_int
      type(c_ptr), value, intent(in) :: instance
      character(kind=c_char), intent(in) :: f(*)
    end function c_save_point_vtk

    integer(c_int) function c_save_body_vtk(instance, f) bind(c, name='MoorDyn_SaveBodyVTK')
      import :: c_ptr, c_char, c_int
      type(c_ptr), value, intent(in) :: instance
      character(kind=c_char), intent(in) :: f(*)
    end function c_save_body_vtk
  end interface

contains

  !> Reads a MoorDyn deck (trailing blanks ignored); c_null_ptr when it cannot be read.
  type(c_ptr) function MD_Create(f)
    character(*), intent(in) :: f
    MD_Create = c_create(trim(f) // c_null_char)
  end function MD_Create

  integer function MD_SetLogFile(instance, f)
    type(c_ptr), intent(in) :: instance
    character(*), intent(in) :: f
    MD_SetLogFile = c_set_log_file(instance, trim(f) // c_null_char)
  end function MD_SetLogFile

  integer function MD_Log(instance, n, f)
    type(c_ptr), intent(in) :: instance
    integer(c_int), intent(in) :: n
    character(*), intent(in) :: f
    MD_Log = c_log(instance, n, trim(f) // c_null_char)
  end function MD_Log

  integer function MD_Init(instance, x, xd)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(in), target, contiguous :: x(:), xd(:)
    MD_Init = MD_INVALID_VALUE  ! arrays shorter than the coupled DOFs are refused
    if (enough(instance, size(x), size(xd))) MD_Init = c_init(instance, c_loc(x), c_loc(xd))
  end function MD_Init

  integer function MD_Init_NoIC(instance, x, xd)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(in), target, contiguous :: x(:), xd(:)
    MD_Init_NoIC = MD_INVALID_VALUE
    if (enough(instance, size(x), size(xd))) &
      MD_Init_NoIC = c_init_noic(instance, c_loc(x), c_loc(xd))
  end function MD_Init_NoIC

  !> Advances from t by dt (t is set to the new time); f receives the forces at it.
  integer function MD_Step(instance, x, xd, f, t, dt)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(in), target, contiguous :: x(:), xd(:)
    real(c_double), intent(inout), target, contiguous :: f(:)
    real(c_double), intent(inout) :: t, dt
    MD_Step = MD_INVALID_VALUE
    if (enough(instance, min(size(x), size(xd)), size(f))) &
      MD_Step = c_step(instance, c_loc(x), c_loc(xd), c_loc(f), t, dt)
  end function MD_Step

  integer function MD_GetFASTtens(instance, n, fht, fvt, aht, avt)
    type(c_ptr), intent(in) :: instance
    integer(c_int), intent(inout) :: n
    real(c_float), intent(inout), target, contiguous :: fht(:), fvt(:), aht(:), avt(:)
    if (size(fht) < n .or. size(fvt) < n .or. size(aht) < n .or. size(avt) < n) then
      MD_GetFASTtens = MD_INVALID_VALUE
      return
    end if
    MD_GetFASTtens = c_fast_tens(instance, n, c_loc(fht), c_loc(fvt), c_loc(aht), c_loc(avt))
  end function MD_GetFASTtens

  !> The state as 64-bit words: data_size (bytes) first, then data of data_size / 8 words.
  integer function MD_Serialize(instance, data_size, data)
    type(c_ptr), intent(in) :: instance
    integer(c_size_t), intent(inout) :: data_size
    integer(c_int64_t), intent(inout), target, contiguous :: data(:)
    MD_Serialize = c_serialize(instance, data_size, c_loc(data))
  end function MD_Serialize

  integer function MD_Deserialize(instance, data)
    type(c_ptr), intent(in) :: instance
    integer(c_int64_t), intent(in), target, contiguous :: data(:)
    MD_Deserialize = c_deserialize(instance, c_loc(data))
  end function MD_Deserialize

  integer function MD_Save(instance, f)
    type(c_ptr), intent(in) :: instance
    character(*), intent(in) :: f
    MD_Save = c_save(instance, trim(f) // c_null_char)
  end function MD_Save

  integer function MD_Load(instance, f)
    type(c_ptr), intent(in) :: instance
    character(*), intent(in) :: f
    MD_Load = c_load(instance, trim(f) // c_null_char)
  end function MD_Load

  integer function MD_GetPointPos(instance, r)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetPointPos = MD_INVALID_VALUE  ! fewer than 3 values: refused before the C call writes 3
    if (size(r) >= 3) MD_GetPointPos = c_point_vector(instance, c_loc(r))
  end function MD_GetPointPos

  integer function MD_GetPointVel(instance, r)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetPointVel = MD_INVALID_VALUE  ! fewer than 3 values: refused before the C call writes 3
    if (size(r) >= 3) MD_GetPointVel = c_point_vel(instance, c_loc(r))
  end function MD_GetPointVel

  integer function MD_GetPointForce(instance, r)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetPointForce = MD_INVALID_VALUE  ! fewer than 3 values: refused before the C call writes 3
    if (size(r) >= 3) MD_GetPointForce = c_point_force(instance, c_loc(r))
  end function MD_GetPointForce

  integer function MD_GetLineNodePos(instance, n, r)
    type(c_ptr), intent(in) :: instance
    integer(c_int), value, intent(in) :: n
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetLineNodePos = MD_INVALID_VALUE  ! fewer than 3 values: refused before the C call writes 3
    if (size(r) >= 3) MD_GetLineNodePos = c_line_node_pos(instance, n, c_loc(r))
  end function MD_GetLineNodePos

  integer function MD_GetLineNodeVel(instance, n, r)
    type(c_ptr), intent(in) :: instance
    integer(c_int), value, intent(in) :: n
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetLineNodeVel = MD_INVALID_VALUE  ! fewer than 3 values: refused before the C call writes 3
    if (size(r) >= 3) MD_GetLineNodeVel = c_line_node_vel(instance, n, c_loc(r))
  end function MD_GetLineNodeVel

  integer function MD_GetLineNodeForce(instance, n, r)
    type(c_ptr), intent(in) :: instance
    integer(c_int), value, intent(in) :: n
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetLineNodeForce = MD_INVALID_VALUE  ! fewer than 3 values: refused before the C call writes 3
    if (size(r) >= 3) MD_GetLineNodeForce = c_line_node_force(instance, n, c_loc(r))
  end function MD_GetLineNodeForce

  ! Whether arrays of na and nb values hold the system's coupled DOFs (a NULL system passes: the C
  ! function answers for it).
  logical function enough(instance, na, nb)
    type(c_ptr), intent(in) :: instance
    integer, intent(in) :: na, nb
    integer(c_int) :: n
    n = 0
    if (MD_NCoupledDOF(instance, n) /= MD_SUCCESS) n = 0
    enough = na >= n .and. nb >= n
  end function enough
  integer function MD_GetLineNodeTen(instance, n, r)
    type(c_ptr), intent(in) :: instance
    integer(c_int), value, intent(in) :: n
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetLineNodeTen = MD_INVALID_VALUE  ! fewer than 3 values: refused before the C call
    if (size(r) >= 3) MD_GetLineNodeTen = c_line_node_ten(instance, n, c_loc(r))
  end function MD_GetLineNodeTen

  !> The body's pose (x, y, z and MoorDyn's angles) and velocity (linear, angular): 6 values each.
  integer function MD_GetBodyState(instance, r, rd)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: r(:), rd(:)
    MD_GetBodyState = MD_INVALID_VALUE  ! fewer than 6 values: refused before the C call writes 6
    if (size(r) >= 6 .and. size(rd) >= 6) &
      MD_GetBodyState = c_body_state(instance, c_loc(r), c_loc(rd))
  end function MD_GetBodyState

  integer function MD_GetBodyPos(instance, r)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetBodyPos = MD_INVALID_VALUE
    if (size(r) >= 3) MD_GetBodyPos = c_body_pos(instance, c_loc(r))
  end function MD_GetBodyPos

  integer function MD_GetBodyAngle(instance, r)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetBodyAngle = MD_INVALID_VALUE
    if (size(r) >= 3) MD_GetBodyAngle = c_body_angle(instance, c_loc(r))
  end function MD_GetBodyAngle

  integer function MD_GetBodyVel(instance, r)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetBodyVel = MD_INVALID_VALUE
    if (size(r) >= 3) MD_GetBodyVel = c_body_vel(instance, c_loc(r))
  end function MD_GetBodyVel

  integer function MD_GetBodyAngVel(instance, r)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetBodyAngVel = MD_INVALID_VALUE
    if (size(r) >= 3) MD_GetBodyAngVel = c_body_angvel(instance, c_loc(r))
  end function MD_GetBodyAngVel

  integer function MD_GetBodyForce(instance, f)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: f(:)
    MD_GetBodyForce = MD_INVALID_VALUE
    if (size(f) >= 6) MD_GetBodyForce = c_body_force(instance, c_loc(f))
  end function MD_GetBodyForce

  integer function MD_GetBodyM(instance, m)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: m(:, :)
    MD_GetBodyM = MD_INVALID_VALUE
    if (size(m) >= 36) MD_GetBodyM = c_body_m(instance, c_loc(m))
  end function MD_GetBodyM

  integer function MD_GetRodNodePos(instance, n, r)
    type(c_ptr), intent(in) :: instance
    integer(c_int), value, intent(in) :: n
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetRodNodePos = MD_INVALID_VALUE
    if (size(r) >= 3) MD_GetRodNodePos = c_rod_node_pos(instance, n, c_loc(r))
  end function MD_GetRodNodePos

  integer function MD_GetRodNodeVel(instance, n, r)
    type(c_ptr), intent(in) :: instance
    integer(c_int), value, intent(in) :: n
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_GetRodNodeVel = MD_INVALID_VALUE
    if (size(r) >= 3) MD_GetRodNodeVel = c_rod_node_vel(instance, n, c_loc(r))
  end function MD_GetRodNodeVel

  integer function MD_GetRodForce(instance, f)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: f(:)
    MD_GetRodForce = MD_INVALID_VALUE
    if (size(f) >= 6) MD_GetRodForce = c_rod_force(instance, c_loc(f))
  end function MD_GetRodForce

  integer function MD_GetRodM(instance, m)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: m(:, :)
    MD_GetRodM = MD_INVALID_VALUE
    if (size(m) >= 36) MD_GetRodM = c_rod_m(instance, c_loc(m))
  end function MD_GetRodM

  ! r: 3 values per point of MD_ExternalWaveKinGetN (moorsim: none).
  integer function MD_ExternalWaveKinGetCoordinates(instance, r)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(inout), target, contiguous :: r(:)
    MD_ExternalWaveKinGetCoordinates = MD_INVALID_VALUE
    if (size(r) >= 1) MD_ExternalWaveKinGetCoordinates = c_wave_coordinates(instance, c_loc(r))
  end function MD_ExternalWaveKinGetCoordinates

  integer function MD_ExternalWaveKinSet(instance, u, ud, t)
    type(c_ptr), intent(in) :: instance
    real(c_double), intent(in), target, contiguous :: u(:), ud(:)
    real(c_double), intent(in) :: t
    MD_ExternalWaveKinSet = MD_INVALID_VALUE
    if (size(u) >= 1 .and. size(ud) >= 1) &
      MD_ExternalWaveKinSet = c_wave_set(instance, c_loc(u), c_loc(ud), t)
  end function MD_ExternalWaveKinSet

  integer function MD_SaveVTK(instance, f)
    type(c_ptr), intent(in) :: instance
    character(*), intent(in) :: f
    MD_SaveVTK = c_save_vtk(instance, trim(f) // c_null_char)
  end function MD_SaveVTK

  integer function MD_SaveLineVTK(instance, f)
    type(c_ptr), intent(in) :: instance
    character(*), intent(in) :: f
    MD_SaveLineVTK = c_save_line_vtk(instance, trim(f) // c_null_char)
  end function MD_SaveLineVTK

  integer function MD_SaveRodVTK(instance, f)
    type(c_ptr), intent(in) :: instance
    character(*), intent(in) :: f
    MD_SaveRodVTK = c_save_rod_vtk(instance, trim(f) // c_null_char)
  end function MD_SaveRodVTK

  integer function MD_SavePointVTK(instance, f)
    type(c_ptr), intent(in) :: instance
    character(*), intent(in) :: f
    MD_SavePointVTK = c_save_point_vtk(instance, trim(f) // c_null_char)
  end function MD_SavePointVTK

  integer function MD_SaveBodyVTK(instance, f)
    type(c_ptr), intent(in) :: instance
    character(*), intent(in) :: f
    MD_SaveBodyVTK = c_save_body_vtk(instance, trim(f) // c_null_char)
  end function MD_SaveBodyVTK
end module moordyn
