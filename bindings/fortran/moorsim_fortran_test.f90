!> Tests of the Fortran binding: strings, optional arguments (NULL in C), checkpoints, error
!> statuses for a null handle, a bad index and non-finite input, and vessel orientations.
!> Arguments: the OC3 MoorDyn deck and tests/data/moordyn/clamped_riser.dat.
program moorsim_fortran_test
  use, intrinsic :: iso_c_binding, only: c_int, c_double, c_ptr, c_null_ptr, c_size_t, c_int8_t, &
                                         c_int64_t
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
  use moorsim
  implicit none

  type(c_ptr) :: h = c_null_ptr, riser = c_null_ptr
  character(len=4096) :: deck, riser_deck
  character(len=32) :: name
  character(len=4) :: short_name
  integer(c_int) :: n, relaxed, converged
  integer(c_size_t) :: nbytes = 0
  integer(c_int8_t), allocatable :: bytes(:)
  real(c_double) :: nan, t, tension, tension_again, simulated, positions(9), velocities(9), &
                    forces(9), moments(9), load(6), offset(6) = 0.0_c_double
  real(c_double) :: roll(3, 3), got(9), top(3), rest(3), moment(3), end_moment(3), before(3)
  real(c_double), parameter :: angle = 0.1_c_double
  integer(c_int) :: status
  integer :: failures = 0, k

  call get_command_argument(1, deck)
  nan = ieee_value(0.0_c_double, ieee_quiet_nan)

  call expect(len(moorsim_version()) >= 5, 'version')
  call expect(moorsim_status_string(MOORSIM_ERROR_INDEX) == 'an index is out of range', &
              'status string')
  ! A null handle.
  call expect(moorsim_system_line_count(c_null_ptr, n) == MOORSIM_ERROR_NULL, 'null handle')
  call expect(moorsim_last_error() == 'moorsim_system_line_count: the system handle is NULL', &
              'null handle message')
  ! A missing file.
  call expect(moorsim_system_create_from_file('/no/such/deck.txt', nan, h) == MOORSIM_ERROR_INPUT, &
              'missing file')
  call expect(index(moorsim_last_error(), '/no/such/deck.txt') > 0, 'missing file message')

  call expect(moorsim_system_create_from_file(trim(deck), nan, h) == MOORSIM_OK, 'create')
  call expect(moorsim_last_error() == '', 'no message after a success')
  call expect(moorsim_system_line_count(h, n) == MOORSIM_OK .and. n == 3, 'line count')
  call expect(moorsim_channel_name(h, 0, name) == MOORSIM_OK .and. name == 'FAIRTEN1', 'channel name')
  call expect(moorsim_channel_name(h, 0, short_name) == MOORSIM_ERROR_INPUT, 'short channel name')
  call expect(moorsim_system_line_id(h, 3, n) == MOORSIM_ERROR_INDEX, 'bad line index')
  ! Statics.
  call expect(moorsim_statics_solve(h, offset) == MOORSIM_OK, 'statics')
  call expect(moorsim_statics_vessel_load(h, load) == MOORSIM_OK .and. load(3) < 0, 'vessel load')
  offset(4) = nan
  call expect(moorsim_statics_solve(h, offset) == MOORSIM_ERROR_INPUT, 'NaN offset')
  ! Dynamics options: a bad name and value are refused; 2 s of relaxation at most.
  call expect(moorsim_dynamics_set_option(h, 'dtOut', 1.0_c_double) == MOORSIM_ERROR_INPUT, &
              'unknown option')
  call expect(moorsim_dynamics_set_option(h, 'TmaxIC', -1.0_c_double) == MOORSIM_ERROR_INPUT, &
              'negative TmaxIC')
  call expect(moorsim_dynamics_set_option(h, 'TmaxIC', 2.0_c_double) == MOORSIM_OK, 'TmaxIC')
  ! Dynamics with the optional arguments left out: the deck positions at rest.
  call expect(moorsim_dynamics_init(h, 0.0_c_double, 0.01_c_double) == MOORSIM_OK, 'init')
  call expect(moorsim_dynamics_relaxation(h, relaxed, converged, simulated) == MOORSIM_OK &
              .and. relaxed == 1 .and. simulated <= 2.0_c_double + 1e-9_c_double, 'relaxation')
  call expect(moorsim_dynamics_coupled_forces(h, forces) == MOORSIM_OK, 'coupled forces')
  positions = [5.2_c_double, 0.0_c_double, -70.0_c_double, -2.6_c_double, 4.5_c_double, &
               -70.0_c_double, -2.6_c_double, -4.5_c_double, -70.0_c_double]
  velocities = 0.0_c_double
  call expect(moorsim_dynamics_step(h, 0.0_c_double, 0.01_c_double, positions, velocities) &
              == MOORSIM_OK, 'step without forces')
  call expect(moorsim_module_calc_output(h, 0.01_c_double, positions, velocities, forces, moments) &
              == MOORSIM_OK .and. abs(moments(1)) <= 0.0_c_double, 'calc_output')
  ! Checkpoint: the size first (buffer left out), then save, step, restore.
  call expect(moorsim_checkpoint_save(h, capacity=0_c_size_t, size=nbytes) == MOORSIM_OK &
              .and. nbytes > 0, 'checkpoint size')
  allocate (bytes(nbytes))
  call expect(moorsim_checkpoint_save(h, bytes, nbytes, nbytes) == MOORSIM_OK, 'checkpoint save')
  call expect(moorsim_dynamics_step(h, 0.01_c_double, 0.01_c_double, positions, velocities, &
                                    forces) == MOORSIM_OK, 'step')
  call expect(moorsim_dynamics_fairlead_tension(h, 0, tension) == MOORSIM_OK, 'tension')
  call expect(moorsim_checkpoint_restore(h, bytes, nbytes) == MOORSIM_OK, 'restore')
  call expect(moorsim_dynamics_time(h, t) == MOORSIM_OK .and. abs(t - 0.01_c_double) < 1e-12_c_double, &
              'restored time')
  call expect(moorsim_dynamics_step(h, 0.01_c_double, 0.01_c_double, positions, velocities, &
                                    forces) == MOORSIM_OK, 'step again')
  call expect(moorsim_dynamics_fairlead_tension(h, 0, tension_again) == MOORSIM_OK &
              .and. same_bits(tension_again, tension), 'bit-identical continuation')
  ! Non-finite input and a bad node index.
  positions(2) = nan
  call expect(moorsim_dynamics_step(h, 0.02_c_double, 0.01_c_double, positions, velocities) &
              == MOORSIM_ERROR_INPUT, 'NaN position')
  call expect(index(moorsim_last_error(), 'not finite') > 0, 'NaN message')
  call expect(moorsim_dynamics_node_tension(h, 0, 21, tension) == MOORSIM_ERROR_INDEX, 'bad node')
  call expect(moorsim_system_destroy(h) == MOORSIM_OK, 'destroy')
  deallocate (bytes)

  ! Vessel orientations: a riser clamped upright to a vessel point 3 m off its anchor, the vessel
  ! rolled by 0.1 rad. R = Rx(angle) as a Fortran matrix (reshape fills it column by column) is
  ! passed row by row, as C takes it: reshape(transpose(roll), [9]). (Each call is made before its
  ! results are compared: Fortran may evaluate the operands of .and. in any order.)
  call get_command_argument(2, riser_deck)
  call expect(moorsim_system_create_from_file(trim(riser_deck), nan, riser) == MOORSIM_OK, 'riser')
  status = moorsim_dynamics_orientations(riser, got)
  call expect(status == MOORSIM_OK .and. got(1) == 1.0_c_double .and. got(2) == 0.0_c_double, &
              'no orientations: the identity')
  roll = reshape([1.0_c_double, 0.0_c_double, 0.0_c_double, &
                  0.0_c_double, cos(angle), sin(angle), &
                  0.0_c_double, -sin(angle), cos(angle)], [3, 3])
  call expect(moorsim_dynamics_set_orientations(riser, reshape(transpose(roll), [9])) &
              == MOORSIM_OK, 'set orientations')
  status = moorsim_dynamics_orientations(riser, got)
  call expect(status == MOORSIM_OK .and. all(got == reshape(transpose(roll), [9])) .and. &
              got(6) == -sin(angle), 'orientations row by row')
  top = [3.0_c_double, 0.0_c_double, -1.0_c_double]
  rest = 0.0_c_double
  call expect(moorsim_dynamics_init(riser, 0.0_c_double, 0.01_c_double, top, rest) == MOORSIM_OK, &
              'riser init')
  do k = 1, 5
    call expect(moorsim_dynamics_step(riser, real(k - 1, c_double)*0.01_c_double, 0.01_c_double, &
                                      top, rest) == MOORSIM_OK, 'riser step')
  end do
  status = moorsim_dynamics_coupled_moments(riser, moment)
  call expect(status == MOORSIM_OK .and. abs(moment(1)) > 1e3_c_double, &
              'the rolled clamp: a moment about x')
  status = moorsim_dynamics_node_moment(riser, 0, 30, end_moment)
  call expect(status == MOORSIM_OK .and. all(moment == -end_moment), &
              'a clamped end B passes minus its moment')
  ! A reflection is refused, naming the coupled point, and changes nothing.
  call expect(moorsim_dynamics_set_orientations(riser, -reshape(transpose(roll), [9])) &
              == MOORSIM_ERROR_INPUT, 'reflection refused')
  call expect(index(moorsim_last_error(), "argument 'rotations': coupled point 0 (deck point 2)") &
              > 0, 'reflection message')
  status = moorsim_dynamics_orientations(riser, got)
  call expect(status == MOORSIM_OK .and. got(5) == cos(angle), 'orientations unchanged')
  ! Left out: cleared, and the moment on the vessel changes at once.
  before = moment
  call expect(moorsim_dynamics_set_orientations(riser) == MOORSIM_OK, 'clear orientations')
  status = moorsim_dynamics_coupled_moments(riser, moment)
  call expect(status == MOORSIM_OK .and. abs(moment(1) - before(1)) > 1e3_c_double, &
              'cleared: the moment changes')
  status = moorsim_dynamics_orientations(riser, got)
  call expect(status == MOORSIM_OK .and. got(6) == 0.0_c_double, 'cleared: the identity')
  call expect(moorsim_system_destroy(riser) == MOORSIM_OK, 'destroy riser')

  if (failures > 0) then
    write (*, '(i0,a)') failures, ' check(s) failed'
    error stop 1
  end if
  write (*, '(a)') 'all Fortran binding checks passed'

contains

  ! Bitwise equality of two doubles.
  logical function same_bits(a, b)
    real(c_double), intent(in) :: a, b
    same_bits = transfer(a, 0_c_int64_t) == transfer(b, 0_c_int64_t)
  end function

  subroutine expect(condition, what)
    logical, intent(in) :: condition
    character(len=*), intent(in) :: what
    if (condition) return
    failures = failures + 1
    write (*, '(a)') 'FAILED: '//what//' (last error: '//moorsim_last_error()//')'
  end subroutine

end program moorsim_fortran_test
