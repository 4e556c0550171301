!> OC3-Hywind under a prescribed surge, through the Fortran module `moorsim` (over the C API).
!>
!> Reads the MoorDyn deck given on the command line (default examples/oc3/lines.txt, the bundled deck, relative
!> to the repository root), finds the initial state by dynamic relaxation
!> (the deck's TmaxIC, CdScaleIC, threshIC), steps 10 s with coupling step 0.01 s while every vessel
!> point surges as x(t) = 5 sin(2 pi t / 20) m, and prints each line's fairlead tension at t = 10 s
!> with 17 significant digits, as examples/cpp/oc3.cpp and examples/c/oc3.c do.
!>
!>   build/user/bindings/fortran/moorsim_example_fortran [MOORDYN_DECK]
program oc3
  use, intrinsic :: iso_c_binding, only: c_int, c_double, c_ptr, c_null_ptr, c_associated
  use, intrinsic :: ieee_arithmetic, only: ieee_value, ieee_quiet_nan
  use moorsim
  implicit none

  real(c_double), parameter :: pi = 3.14159265358979323846264338327950288_c_double
  real(c_double), parameter :: amplitude = 5.0_c_double  ! m
  real(c_double), parameter :: period = 20.0_c_double    ! s
  real(c_double), parameter :: dt = 0.01_c_double        ! coupling step, s
  integer, parameter :: steps = 1000                     ! 10 s

  type(c_ptr) :: system = c_null_ptr
  character(len=4096) :: deck
  integer(c_int) :: coupled, lines, point, id, k
  real(c_double), allocatable :: r0(:), positions(:), velocities(:), forces(:)
  real(c_double) :: tension

  if (command_argument_count() > 1) then
    write (*, '(a)') 'usage: moorsim_example_fortran [MOORDYN_DECK]'
    stop 2
  end if
  deck = 'examples/oc3/lines.txt'
  if (command_argument_count() == 1) call get_command_argument(1, deck)

  ! NaN depth: the water depth of the deck.
  call check(moorsim_system_create_from_file(trim(deck), ieee_value(0.0_c_double, ieee_quiet_nan), &
                                             system), 'reading the deck')
  call check(moorsim_system_coupled_point_count(system, coupled), 'counting coupled points')
  call check(moorsim_system_line_count(system, lines), 'counting lines')
  allocate (r0(3*coupled), positions(3*coupled), velocities(3*coupled), forces(3*coupled))
  do k = 0, coupled - 1
    call check(moorsim_system_coupled_point(system, k, point), 'finding a coupled point')
    call check(moorsim_system_point_position(system, point, r0(3*k + 1:3*k + 3)), &
               'reading its position')
  end do

  ! Init at t = 0 (with relaxation), then the coupling steps.
  call surge(0.0_c_double)
  call check(moorsim_dynamics_init(system, 0.0_c_double, dt, positions, velocities), 'initialising')
  do k = 1, steps
    call surge(real(k, c_double)*dt)
    call check(moorsim_dynamics_step(system, real(k - 1, c_double)*dt, dt, positions, velocities, &
                                     forces), 'stepping')
  end do
  do k = 0, lines - 1
    call check(moorsim_system_line_id(system, k, id), 'reading a line id')
    call check(moorsim_dynamics_fairlead_tension(system, k, tension), 'reading a tension')
    ! 17 significant digits (ES24.16), as C's %.17g.
    write (*, '(a,i0,1x,es24.16e3)') 'FAIRTEN', id, tension
  end do
  call check(moorsim_system_destroy(system), 'releasing the system')
  deallocate (r0, positions, velocities, forces)

contains

  ! The coupled points' kinematics at time t: the deck positions r0 moved by the surge.
  subroutine surge(t)
    real(c_double), intent(in) :: t
    real(c_double) :: w, x, v
    integer :: j
    w = 2.0_c_double*pi/period
    x = amplitude*sin(w*t)
    v = (amplitude*w)*cos(w*t)  ! parenthesised: the order C and C++ evaluate it in
    positions = r0
    do j = 0, coupled - 1
      positions(3*j + 1) = positions(3*j + 1) + x
      velocities(3*j + 1:3*j + 3) = [v, 0.0_c_double, 0.0_c_double]
    end do
  end subroutine

  ! Stops with the library's message when a call failed.
  subroutine check(status, what)
    integer(c_int), intent(in) :: status
    character(len=*), intent(in) :: what
    integer(c_int) :: ignored
    if (status == MOORSIM_OK) return
    write (*, '(a)') what//' failed ('//moorsim_status_string(status)//'): '//moorsim_last_error()
    if (c_associated(system)) ignored = moorsim_system_destroy(system)
    error stop 1
  end subroutine

end program oc3
