!> moorsim: the Fortran binding, a module over the C API (include/moorsim/moorsim.h) with
!> iso_c_binding. Reference: docs/api-fortran.md.
!>
!> Every function returns an integer(c_int) status (MOORSIM_OK = 0); moorsim_last_error() gives the
!> message of the last call. Handles are type(c_ptr). Indices are 0-based as in C (line 0 is the
!> deck's first line; nodes are 0 = end A, the anchor end, to N = end B, the fairlead end). Arrays of
!> vectors hold 3 consecutive values (x, y, z) per point. Arguments that C allows to be NULL are
!> OPTIONAL here: leave them out to pass NULL. Units are SI, angles in rad.
module moorsim
  use, intrinsic :: iso_c_binding, only: c_int, c_double, c_size_t, c_char, c_ptr, c_null_char, &
                                         c_null_ptr, c_associated, c_f_pointer, c_int8_t
  implicit none
  private

  ! Status codes (MOORSIM_STATUS_LIST of moorsim.h).
  integer(c_int), parameter, public :: MOORSIM_OK = 0
  integer(c_int), parameter, public :: MOORSIM_ERROR_INPUT = 1
  integer(c_int), parameter, public :: MOORSIM_ERROR_SOLVER = 2
  integer(c_int), parameter, public :: MOORSIM_ERROR_NULL = 3
  integer(c_int), parameter, public :: MOORSIM_ERROR_INDEX = 4
  integer(c_int), parameter, public :: MOORSIM_ERROR_INTERNAL = 5
  ! Point kinds.
  integer(c_int), parameter, public :: MOORSIM_POINT_FIXED = 0
  integer(c_int), parameter, public :: MOORSIM_POINT_VESSEL = 1
  integer(c_int), parameter, public :: MOORSIM_POINT_FREE = 2
  ! Jacobians and operating-point vectors of a linearization.
  integer(c_int), parameter, public :: MOORSIM_DXDX = 0, MOORSIM_DXDU = 1, MOORSIM_DYDX = 2, &
                                       MOORSIM_DYDU = 3
  integer(c_int), parameter, public :: MOORSIM_OP_X = 0, MOORSIM_OP_XDOT = 1, MOORSIM_OP_U = 2, &
                                       MOORSIM_OP_Y = 3

  ! Procedures taking or returning strings: Fortran wrappers below.
  public :: moorsim_version, moorsim_last_error, moorsim_status_string
  public :: moorsim_system_create_from_file, moorsim_system_create_from_string
  public :: moorsim_channel_name, moorsim_checkpoint_save_file, moorsim_checkpoint_restore_file
  public :: moorsim_dynamics_set_option
  ! The other C functions, bound directly.
  public :: moorsim_system_destroy, moorsim_system_line_count, moorsim_system_point_count
  public :: moorsim_system_coupled_point_count, moorsim_system_coupled_point
  public :: moorsim_system_line_id, moorsim_system_line_segment_count
  public :: moorsim_system_point_id, moorsim_system_point_kind, moorsim_system_point_position
  public :: moorsim_system_depth
  public :: moorsim_statics_solve, moorsim_statics_fairlead_tension, moorsim_statics_anchor_tension
  public :: moorsim_statics_point_position, moorsim_statics_vessel_load, moorsim_statics_stiffness
  public :: moorsim_dynamics_init, moorsim_dynamics_relaxation, moorsim_dynamics_step
  public :: moorsim_dynamics_time, moorsim_dynamics_state_size, moorsim_dynamics_coupled_forces
  public :: moorsim_dynamics_node_position, moorsim_dynamics_node_velocity
  public :: moorsim_dynamics_node_tension, moorsim_dynamics_fairlead_tension
  public :: moorsim_dynamics_anchor_tension, moorsim_dynamics_point_force
  public :: moorsim_dynamics_point_position, moorsim_dynamics_set_node_loads
  public :: moorsim_dynamics_coupled_moments, moorsim_dynamics_node_moment
  public :: moorsim_dynamics_set_orientations, moorsim_dynamics_orientations
  public :: moorsim_channel_count, moorsim_channel_value
  public :: moorsim_module_update_states, moorsim_module_calc_output, moorsim_module_linearize
  public :: moorsim_module_jacobian, moorsim_module_operating_point, moorsim_module_end
  public :: moorsim_checkpoint_save, moorsim_checkpoint_restore

  interface
    ! ---- C functions behind the string wrappers ----
    function c_moorsim_version() result(p) bind(c, name="moorsim_version")
      import :: c_ptr
      type(c_ptr) :: p
    end function
    function c_moorsim_last_error() result(p) bind(c, name="moorsim_last_error")
      import :: c_ptr
      type(c_ptr) :: p
    end function
    function c_moorsim_status_string(status) result(p) bind(c, name="moorsim_status_string")
      import :: c_ptr, c_int
      integer(c_int), value :: status
      type(c_ptr) :: p
    end function
    function c_strlen(s) result(n) bind(c, name="strlen")
      import :: c_ptr, c_size_t
      type(c_ptr), value :: s
      integer(c_size_t) :: n
    end function
    function c_moorsim_system_create_from_file(path, depth, handle) result(status) &
        bind(c, name="moorsim_system_create_from_file")
      import :: c_char, c_double, c_ptr, c_int
      character(kind=c_char), intent(in) :: path(*)
      real(c_double), value :: depth
      type(c_ptr), intent(out) :: handle
      integer(c_int) :: status
    end function
    function c_moorsim_system_create_from_string(text, name, depth, handle) result(status) &
        bind(c, name="moorsim_system_create_from_string")
      import :: c_char, c_double, c_ptr, c_int
      character(kind=c_char), intent(in) :: text(*), name(*)
      real(c_double), value :: depth
      type(c_ptr), intent(out) :: handle
      integer(c_int) :: status
    end function
    function c_moorsim_channel_name(handle, channel, buffer, capacity) result(status) &
        bind(c, name="moorsim_channel_name")
      import :: c_ptr, c_int, c_char, c_size_t
      type(c_ptr), value :: handle
      integer(c_int), value :: channel
      character(kind=c_char), intent(out) :: buffer(*)
      integer(c_size_t), value :: capacity
      integer(c_int) :: status
    end function
    function c_moorsim_checkpoint_save_file(handle, path) result(status) &
        bind(c, name="moorsim_checkpoint_save_file")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: handle
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int) :: status
    end function
    function c_moorsim_dynamics_set_option(handle, name, value) result(status) &
        bind(c, name="moorsim_dynamics_set_option")
      import :: c_ptr, c_char, c_double, c_int
      type(c_ptr), value :: handle
      character(kind=c_char), intent(in) :: name(*)
      real(c_double), value :: value
      integer(c_int) :: status
    end function
    function c_moorsim_checkpoint_restore_file(handle, path) result(status) &
        bind(c, name="moorsim_checkpoint_restore_file")
      import :: c_ptr, c_char, c_int
      type(c_ptr), value :: handle
      character(kind=c_char), intent(in) :: path(*)
      integer(c_int) :: status
    end function

    ! ---- Systems ----
    function moorsim_system_destroy(handle) result(status) bind(c, name="moorsim_system_destroy")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int) :: status
    end function
    function moorsim_system_line_count(handle, count) result(status) &
        bind(c, name="moorsim_system_line_count")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: count
      integer(c_int) :: status
    end function
    function moorsim_system_point_count(handle, count) result(status) &
        bind(c, name="moorsim_system_point_count")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: count
      integer(c_int) :: status
    end function
    function moorsim_system_coupled_point_count(handle, count) result(status) &
        bind(c, name="moorsim_system_coupled_point_count")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: count
      integer(c_int) :: status
    end function
    function moorsim_system_coupled_point(handle, coupled, point) result(status) &
        bind(c, name="moorsim_system_coupled_point")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), value :: coupled
      integer(c_int), intent(out) :: point
      integer(c_int) :: status
    end function
    function moorsim_system_line_id(handle, line, id) result(status) &
        bind(c, name="moorsim_system_line_id")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), value :: line
      integer(c_int), intent(out) :: id
      integer(c_int) :: status
    end function
    function moorsim_system_line_segment_count(handle, line, segments) result(status) &
        bind(c, name="moorsim_system_line_segment_count")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), value :: line
      integer(c_int), intent(out) :: segments
      integer(c_int) :: status
    end function
    function moorsim_system_point_id(handle, point, id) result(status) &
        bind(c, name="moorsim_system_point_id")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), value :: point
      integer(c_int), intent(out) :: id
      integer(c_int) :: status
    end function
    function moorsim_system_point_kind(handle, point, kind) result(status) &
        bind(c, name="moorsim_system_point_kind")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), value :: point
      integer(c_int), intent(out) :: kind
      integer(c_int) :: status
    end function
    function moorsim_system_point_position(handle, point, position) result(status) &
        bind(c, name="moorsim_system_point_position")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: point
      real(c_double), intent(out) :: position(3)
      integer(c_int) :: status
    end function
    function moorsim_system_depth(handle, depth) result(status) bind(c, name="moorsim_system_depth")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: depth
      integer(c_int) :: status
    end function

    ! ---- Quasi-static analysis ----
    function moorsim_statics_solve(handle, offset) result(status) bind(c, name="moorsim_statics_solve")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(in) :: offset(6)
      integer(c_int) :: status
    end function
    function moorsim_statics_fairlead_tension(handle, line, tension) result(status) &
        bind(c, name="moorsim_statics_fairlead_tension")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: line
      real(c_double), intent(out) :: tension
      integer(c_int) :: status
    end function
    function moorsim_statics_anchor_tension(handle, line, tension) result(status) &
        bind(c, name="moorsim_statics_anchor_tension")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: line
      real(c_double), intent(out) :: tension
      integer(c_int) :: status
    end function
    function moorsim_statics_point_position(handle, point, position) result(status) &
        bind(c, name="moorsim_statics_point_position")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: point
      real(c_double), intent(out) :: position(3)
      integer(c_int) :: status
    end function
    function moorsim_statics_vessel_load(handle, load) result(status) &
        bind(c, name="moorsim_statics_vessel_load")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: load(6)
      integer(c_int) :: status
    end function
    !> stiffness(6 i + j + 1) = K(i+1, j+1) (row-major, as in C): reshape with order=[2, 1].
    function moorsim_statics_stiffness(handle, stiffness) result(status) &
        bind(c, name="moorsim_statics_stiffness")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: stiffness(36)
      integer(c_int) :: status
    end function

    ! ---- Dynamic analysis ----
    function moorsim_dynamics_init(handle, t0, dt_coupling, positions, velocities) result(status) &
        bind(c, name="moorsim_dynamics_init")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), value :: t0, dt_coupling
      real(c_double), intent(in), optional :: positions(*), velocities(*)
      integer(c_int) :: status
    end function
    function moorsim_dynamics_relaxation(handle, relaxed, converged, simulated_time) result(status) &
        bind(c, name="moorsim_dynamics_relaxation")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: relaxed, converged
      real(c_double), intent(out) :: simulated_time
      integer(c_int) :: status
    end function
    function moorsim_dynamics_step(handle, t, dt, positions, velocities, forces) result(status) &
        bind(c, name="moorsim_dynamics_step")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), value :: t, dt
      real(c_double), intent(in) :: positions(*), velocities(*)
      real(c_double), intent(out), optional :: forces(*)
      integer(c_int) :: status
    end function
    function moorsim_dynamics_time(handle, t) result(status) bind(c, name="moorsim_dynamics_time")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: t
      integer(c_int) :: status
    end function
    function moorsim_dynamics_state_size(handle, n) result(status) &
        bind(c, name="moorsim_dynamics_state_size")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: n
      integer(c_int) :: status
    end function
    function moorsim_dynamics_coupled_forces(handle, forces) result(status) &
        bind(c, name="moorsim_dynamics_coupled_forces")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: forces(*)
      integer(c_int) :: status
    end function
    !> moments: 3 per coupled point, N m (the bending moments of the line ends clamped there).
    function moorsim_dynamics_coupled_moments(handle, moments) result(status) &
        bind(c, name="moorsim_dynamics_coupled_moments")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: moments(*)
      integer(c_int) :: status
    end function
    !> The bending moment vector at a node, N m (node 0: the root moment).
    function moorsim_dynamics_node_moment(handle, line, node, moment) result(status) &
        bind(c, name="moorsim_dynamics_node_moment")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: line, node
      real(c_double), intent(out) :: moment(3)
      integer(c_int) :: status
    end function
    function moorsim_dynamics_node_position(handle, line, node, position) result(status) &
        bind(c, name="moorsim_dynamics_node_position")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: line, node
      real(c_double), intent(out) :: position(3)
      integer(c_int) :: status
    end function
    function moorsim_dynamics_node_velocity(handle, line, node, velocity) result(status) &
        bind(c, name="moorsim_dynamics_node_velocity")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: line, node
      real(c_double), intent(out) :: velocity(3)
      integer(c_int) :: status
    end function
    function moorsim_dynamics_node_tension(handle, line, node, tension) result(status) &
        bind(c, name="moorsim_dynamics_node_tension")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: line, node
      real(c_double), intent(out) :: tension
      integer(c_int) :: status
    end function
    function moorsim_dynamics_fairlead_tension(handle, line, tension) result(status) &
        bind(c, name="moorsim_dynamics_fairlead_tension")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: line
      real(c_double), intent(out) :: tension
      integer(c_int) :: status
    end function
    function moorsim_dynamics_anchor_tension(handle, line, tension) result(status) &
        bind(c, name="moorsim_dynamics_anchor_tension")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: line
      real(c_double), intent(out) :: tension
      integer(c_int) :: status
    end function
    function moorsim_dynamics_point_force(handle, point, force) result(status) &
        bind(c, name="moorsim_dynamics_point_force")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: point
      real(c_double), intent(out) :: force(3)
      integer(c_int) :: status
    end function
    function moorsim_dynamics_point_position(handle, point, position) result(status) &
        bind(c, name="moorsim_dynamics_point_position")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: point
      real(c_double), intent(out) :: position(3)
      integer(c_int) :: status
    end function
    !> loads: 3 per node, N+1 nodes; leave out to remove the line's loads.
    function moorsim_dynamics_set_node_loads(handle, line, loads) result(status) &
        bind(c, name="moorsim_dynamics_set_node_loads")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: line
      real(c_double), intent(in), optional :: loads(*)
      integer(c_int) :: status
    end function
    !> rotations: 9 per coupled point, the vessel-to-world rotation R ROW BY ROW as in C (R11 R12
    !> R13 R21 ...): for a Fortran matrix r(3, 3) pass reshape(transpose(r), [9]) per point, or an
    !> array rot(3, 3, n) with rot(:, :, k) = transpose(R of coupled point k). Leave out to clear.
    function moorsim_dynamics_set_orientations(handle, rotations) result(status) &
        bind(c, name="moorsim_dynamics_set_orientations")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(in), optional :: rotations(*)
      integer(c_int) :: status
    end function
    !> rotations: 9 per coupled point, row by row (the identity when none are set).
    function moorsim_dynamics_orientations(handle, rotations) result(status) &
        bind(c, name="moorsim_dynamics_orientations")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), intent(out) :: rotations(*)
      integer(c_int) :: status
    end function

    ! ---- Output channels ----
    function moorsim_channel_count(handle, count) result(status) bind(c, name="moorsim_channel_count")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: count
      integer(c_int) :: status
    end function
    function moorsim_channel_value(handle, channel, value) result(status) &
        bind(c, name="moorsim_channel_value")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      integer(c_int), value :: channel
      real(c_double), intent(out) :: value
      integer(c_int) :: status
    end function

    ! ---- Module interface ----
    !> positions, velocities: 3 per coupled point per input, input after input (count inputs).
    function moorsim_module_update_states(handle, t, count, times, positions, velocities) &
        result(status) bind(c, name="moorsim_module_update_states")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), value :: t
      integer(c_int), value :: count
      real(c_double), intent(in) :: times(*), positions(*), velocities(*)
      integer(c_int) :: status
    end function
    function moorsim_module_calc_output(handle, t, positions, velocities, forces, moments) &
        result(status) bind(c, name="moorsim_module_calc_output")
      import :: c_ptr, c_int, c_double
      type(c_ptr), value :: handle
      real(c_double), value :: t
      real(c_double), intent(in) :: positions(*), velocities(*)
      real(c_double), intent(out) :: forces(*)
      real(c_double), intent(out), optional :: moments(*)
      integer(c_int) :: status
    end function
    function moorsim_module_linearize(handle, nx, nu, ny) result(status) &
        bind(c, name="moorsim_module_linearize")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int), intent(out) :: nx, nu, ny
      integer(c_int) :: status
    end function
    !> matrix: row-major, as in C (reshape with order=[2, 1] for a Fortran array).
    function moorsim_module_jacobian(handle, which, matrix, capacity) result(status) &
        bind(c, name="moorsim_module_jacobian")
      import :: c_ptr, c_int, c_double, c_size_t
      type(c_ptr), value :: handle
      integer(c_int), value :: which
      real(c_double), intent(out) :: matrix(*)
      integer(c_size_t), value :: capacity
      integer(c_int) :: status
    end function
    function moorsim_module_operating_point(handle, which, values, capacity) result(status) &
        bind(c, name="moorsim_module_operating_point")
      import :: c_ptr, c_int, c_double, c_size_t
      type(c_ptr), value :: handle
      integer(c_int), value :: which
      real(c_double), intent(out) :: values(*)
      integer(c_size_t), value :: capacity
      integer(c_int) :: status
    end function
    function moorsim_module_end(handle) result(status) bind(c, name="moorsim_module_end")
      import :: c_ptr, c_int
      type(c_ptr), value :: handle
      integer(c_int) :: status
    end function

    ! ---- Checkpoints ----
    !> Leave out buffer to get only the size.
    function moorsim_checkpoint_save(handle, buffer, capacity, size) result(status) &
        bind(c, name="moorsim_checkpoint_save")
      import :: c_ptr, c_int, c_int8_t, c_size_t
      type(c_ptr), value :: handle
      integer(c_int8_t), intent(out), optional :: buffer(*)
      integer(c_size_t), value :: capacity
      integer(c_size_t), intent(out) :: size
      integer(c_int) :: status
    end function
    function moorsim_checkpoint_restore(handle, buffer, size) result(status) &
        bind(c, name="moorsim_checkpoint_restore")
      import :: c_ptr, c_int, c_int8_t, c_size_t
      type(c_ptr), value :: handle
      integer(c_int8_t), intent(in) :: buffer(*)
      integer(c_size_t), value :: size
      integer(c_int) :: status
    end function
  end interface

contains

  ! A NUL-terminated C string as a Fortran string ("" for NULL).
  function from_c_string(p) result(s)
    type(c_ptr), intent(in) :: p
    character(len=:), allocatable :: s
    character(kind=c_char), pointer :: chars(:)
    integer :: i, n
    if (.not. c_associated(p)) then
      s = ""
      return
    end if
    n = int(c_strlen(p))
    call c_f_pointer(p, chars, [n])
    allocate (character(len=n) :: s)
    do i = 1, n
      s(i:i) = chars(i)
    end do
  end function

  ! A Fortran string (trailing blanks removed) as a NUL-terminated C string.
  pure function to_c_string(s) result(c)
    character(len=*), intent(in) :: s
    character(kind=c_char, len=len_trim(s) + 1) :: c
    c = trim(s)//c_null_char
  end function

  !> The library version, "major.minor.patch".
  function moorsim_version() result(s)
    character(len=:), allocatable :: s
    s = from_c_string(c_moorsim_version())
  end function

  !> The message of the last call on this thread ("" after a success).
  function moorsim_last_error() result(s)
    character(len=:), allocatable :: s
    s = from_c_string(c_moorsim_last_error())
  end function

  !> A description of a status code.
  function moorsim_status_string(status) result(s)
    integer(c_int), intent(in) :: status
    character(len=:), allocatable :: s
    s = from_c_string(c_moorsim_status_string(status))
  end function

  !> Reads a MAP or MoorDyn deck into a new handle. depth: water depth in m, or a NaN
  !> (ieee_value(0d0, ieee_quiet_nan)) for the deck's.
  function moorsim_system_create_from_file(path, depth, handle) result(status)
    character(len=*), intent(in) :: path
    real(c_double), intent(in) :: depth
    type(c_ptr), intent(out) :: handle
    integer(c_int) :: status
    handle = c_null_ptr
    status = c_moorsim_system_create_from_file(to_c_string(path), depth, handle)
  end function

  !> The same from deck text (lines separated by new_line('a')); name stands for the file in
  !> messages.
  function moorsim_system_create_from_string(text, name, depth, handle) result(status)
    character(len=*), intent(in) :: text, name
    real(c_double), intent(in) :: depth
    type(c_ptr), intent(out) :: handle
    integer(c_int) :: status
    handle = c_null_ptr
    status = c_moorsim_system_create_from_string(to_c_string(text), to_c_string(name), depth, handle)
  end function

  !> A channel's name (blank-padded into name; MOORSIM_ERROR_INPUT when it does not fit).
  function moorsim_channel_name(handle, channel, name) result(status)
    type(c_ptr), intent(in) :: handle
    integer(c_int), intent(in) :: channel
    character(len=*), intent(out) :: name
    integer(c_int) :: status
    character(kind=c_char) :: buffer(len(name) + 1)
    integer :: i
    name = ""
    status = c_moorsim_channel_name(handle, channel, buffer, int(size(buffer), c_size_t))
    if (status /= MOORSIM_OK) return
    do i = 1, len(name)
      if (buffer(i) == c_null_char) exit
      name(i:i) = buffer(i)
    end do
  end function

  !> Overrides a dynamics option of the deck by its MoorDyn name (dtM, TmaxIC, dtIC, CdScaleIC,
  !> threshIC), from the next moorsim_dynamics_init on.
  function moorsim_dynamics_set_option(handle, name, value) result(status)
    type(c_ptr), intent(in) :: handle
    character(len=*), intent(in) :: name
    real(c_double), intent(in) :: value
    integer(c_int) :: status
    status = c_moorsim_dynamics_set_option(handle, to_c_string(name), value)
  end function

  !> Saves the dynamic state to a file.
  function moorsim_checkpoint_save_file(handle, path) result(status)
    type(c_ptr), intent(in) :: handle
    character(len=*), intent(in) :: path
    integer(c_int) :: status
    status = c_moorsim_checkpoint_save_file(handle, to_c_string(path))
  end function

  !> Restores the dynamic state from a file.
  function moorsim_checkpoint_restore_file(handle, path) result(status)
    type(c_ptr), intent(in) :: handle
    character(len=*), intent(in) :: path
    integer(c_int) :: status
    status = c_moorsim_checkpoint_restore_file(handle, to_c_string(path))
  end function

end module moorsim
