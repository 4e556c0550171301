! The MoorDyn driver of bindings/moordyn/moordyn_client.c written with MoorDyn's Fortran module
! (the mirror, bindings/fortran/moordyn.f90): the same deck, surge and printed lines, so that the
! ctest moordyn_fortran_agrees compares the two outputs. Also checks the codes of a few bad calls.
! With a second deck (md_BodiesAndRods: a free body with a rigid and a pinned rod; ctest
! moordyn_fortran_bodies) it checks the body and rod functions on it too, printing nothing more.
! Usage: moordyn_fortran_test DECK [BODIES_DECK]
program moordyn_fortran_test
  use, intrinsic :: iso_c_binding, only: c_ptr, c_int, c_double, c_float, c_associated
  use moordyn
  implicit none
  type(c_ptr) :: system, point, line
  character(len=4096) :: deck
  integer(c_int) :: n_dof, n_points, n_lines, p, kind, err, n
  integer :: i, k, step
  real(c_double), allocatable :: x(:), xd(:), x0(:), f(:)
  real(c_float), allocatable :: fh(:), fv(:), ah(:), av(:)
  real(c_double) :: t, dt, ten, s, v, r(3), short(2)
  real(c_double), parameter :: pi = 3.14159265358979323846_c_double

  call get_command_argument(1, deck)
  system = MD_Create(deck)
  if (.not. c_associated(system)) error stop "MD_Create failed"
  err = MD_NCoupledDOF(system, n_dof)
  err = MD_GetNumberPoints(system, n_points)
  err = MD_GetNumberLines(system, n_lines)
  allocate (x(n_dof), xd(n_dof), x0(n_dof), f(n_dof), fh(n_lines), fv(n_lines), ah(n_lines), &
            av(n_lines))
  xd = 0.0_c_double
  k = 0
  do p = 1, n_points
    point = MD_GetPoint(system, p)
    err = MD_GetPointType(point, kind)
    if (kind == -1) then
      err = MD_GetPointPos(point, r)
      x0(k + 1:k + 3) = r
      k = k + 3
    end if
  end do
  x = x0
  if (MD_Init(system, x, xd) /= MD_SUCCESS) error stop "MD_Init failed"
  ! Bad calls give MoorDyn's codes.
  if (MD_GetLineFairTen(MD_GetLine(system, 0), ten) /= MD_INVALID_VALUE) error stop "line 0"
  if (MD_GetPointPos(MD_GetPoint(system, 1), short) /= MD_INVALID_VALUE) error stop "short array"
  if (MD_Step(system, x(1:3), xd, f, t, dt) /= MD_INVALID_VALUE) error stop "short x"
  t = 0.0_c_double
  dt = 0.01_c_double
  do step = 1, 1000
    s = 4.0_c_double * sin(2.0_c_double * pi * t / 20.0_c_double)
    v = 4.0_c_double * 2.0_c_double * pi / 20.0_c_double * cos(2.0_c_double * pi * t / 20.0_c_double)
    x = x0
    xd = 0.0_c_double
    do i = 1, n_dof, 3
      x(i) = x0(i) + s
      xd(i) = v
    end do
    err = MD_Step(system, x, xd, f, t, dt)
    if (err /= MD_SUCCESS) error stop "MD_Step failed"
  end do
  n = n_lines
  if (MD_GetFASTtens(system, n, fh, fv, ah, av) /= MD_SUCCESS) error stop "MD_GetFASTtens failed"
  write (*, '(A,F0.2,A)') "t = ", t, " s"
  do i = 1, n_lines
    line = MD_GetLine(system, i)
    if (MD_GetLineFairTen(line, ten) /= MD_SUCCESS) error stop "MD_GetLineFairTen failed"
    write (*, '(A,I0,A,F0.1,A,F0.1,A,F0.1,A,F0.1,A,F0.1,A)') "line ", i, ": fairlead tension ", &
      ten, " N (H ", fh(i), " N, V ", fv(i), " N), anchor H ", ah(i), " N V ", av(i), " N"
  end do
  if (MD_Close(system) /= MD_SUCCESS) error stop "MD_Close failed"
  ! A main program's allocatables outlive it: freed here, or LeakSanitizer reports them.
  deallocate (x, xd, x0, f, fh, fv, ah, av)
  if (command_argument_count() >= 2) call bodies_and_rods()

contains

  ! md_BodiesAndRods: no coupled DOFs; body 1 free, rod 1 rigidly on it from (0, 0, 2) to (0, 0, 15)
  ! (3 segments), rod 2 pinned to it; three lines of 50 segments.
  subroutine bodies_and_rods()
    real(c_double) :: none(1), r6(6), rd6(6), v3(3), a(3), b(3), f6(6), m(6, 6), tt, ddt
    type(c_ptr) :: body, rod
    integer(c_int) :: count, id
    call get_command_argument(2, deck)
    system = MD_Create(deck)
    if (.not. c_associated(system)) error stop "MD_Create (bodies) failed"
    if (MD_NCoupledDOF(system, count) /= MD_SUCCESS .or. count /= 0) error stop "bodies: DOFs"
    if (MD_GetNumberBodies(system, count) /= MD_SUCCESS .or. count /= 1) error stop "bodies"
    if (MD_GetNumberRods(system, count) /= MD_SUCCESS .or. count /= 2) error stop "rods"
    body = MD_GetBody(system, 1)
    rod = MD_GetRod(system, 1)
    if (c_associated(MD_GetBody(system, 2))) error stop "body 2 exists"
    if (MD_GetBodyID(body, id) /= MD_SUCCESS .or. id /= 1) error stop "body ID"
    if (MD_GetBodyType(body, id) /= MD_SUCCESS .or. id /= 0) error stop "body type (free: 0)"
    if (MD_GetRodType(rod, id) /= MD_SUCCESS .or. id /= 2) error stop "rod type (on a body: 2)"
    if (MD_GetRodType(MD_GetRod(system, 2), id) /= MD_SUCCESS .or. id /= 1) error stop "rod 2 type"
    if (MD_GetRodN(rod, count) /= MD_SUCCESS .or. count /= 3) error stop "rod N"
    if (MD_GetRodNumberNodes(rod, count) /= MD_SUCCESS .or. count /= 4) error stop "rod nodes"
    none = 0.0_c_double
    if (MD_Init(system, none, none) /= MD_SUCCESS) error stop "MD_Init (bodies) failed"
    tt = 0.0_c_double
    ddt = 0.01_c_double
    do step = 1, 5
      if (MD_Step(system, none, none, none, tt, ddt) /= MD_SUCCESS) error stop "MD_Step (bodies)"
    end do
    if (MD_GetBodyState(body, r6, rd6) /= MD_SUCCESS) error stop "MD_GetBodyState"
    ! The single getters give the state's numbers (bit for bit: no difference at all).
    if (MD_GetBodyPos(body, v3) /= MD_SUCCESS .or. differ(v3, r6(1:3))) error stop "MD_GetBodyPos"
    if (MD_GetBodyAngle(body, v3) /= MD_SUCCESS .or. differ(v3, r6(4:6))) error stop "angles"
    if (MD_GetBodyVel(body, v3) /= MD_SUCCESS .or. differ(v3, rd6(1:3))) error stop "MD_GetBodyVel"
    if (MD_GetBodyAngVel(body, v3) /= MD_SUCCESS .or. differ(v3, rd6(4:6))) error stop "ang. vel."
    if (MD_GetBodyForce(body, f6) /= MD_SUCCESS) error stop "MD_GetBodyForce"
    ! The mass matrix about the reference point: at least the body's own 1e6 kg, symmetric.
    if (MD_GetBodyM(body, m) /= MD_SUCCESS .or. m(1, 1) < 1e6_c_double) error stop "MD_GetBodyM"
    if (maxval(abs(m - transpose(m))) > 1e-9_c_double * maxval(abs(m))) error stop "M symmetric"
    if (MD_GetRodNodePos(rod, 0, a) /= MD_SUCCESS) error stop "MD_GetRodNodePos"
    if (MD_GetRodNodePos(rod, 3, b) /= MD_SUCCESS) error stop "MD_GetRodNodePos"
    ! Rigid: 13 m from end A to end B, to rounding.
    if (abs(norm2(b - a) - 13.0_c_double) > 1e-9_c_double) error stop "rod length"
    if (MD_GetRodNodeVel(rod, 3, v3) /= MD_SUCCESS) error stop "MD_GetRodNodeVel"
    if (MD_GetRodForce(rod, f6) /= MD_SUCCESS) error stop "MD_GetRodForce"
    if (MD_GetRodM(rod, m) /= MD_SUCCESS .or. m(1, 1) <= 0.0_c_double) error stop "MD_GetRodM"
    if (MD_GetLineNodeTen(MD_GetLine(system, 1), 25, v3) /= MD_SUCCESS .or. norm2(v3) <= 0.0) &
      error stop "MD_GetLineNodeTen"
    ! Bad indices and short arrays: MoorDyn's code.
    if (MD_GetRodNodePos(rod, 4, a) /= MD_INVALID_VALUE) error stop "rod node 4"
    if (MD_GetBodyState(body, r6(1:5), rd6) /= MD_INVALID_VALUE) error stop "short state"
    if (MD_GetRodForce(rod, f6(1:3)) /= MD_INVALID_VALUE) error stop "short force"
    if (MD_GetLineNodeTen(MD_GetLine(system, 1), 51, v3) /= MD_INVALID_VALUE) error stop "node 51"
    ! VTK snapshots of a body and a point, and what moorsim lacks: MoorDyn's code.
    if (MD_SaveBodyVTK(body, "body1.vtp") /= MD_SUCCESS) error stop "MD_SaveBodyVTK"
    if (MD_SavePointVTK(MD_GetPoint(system, 2), "point2.vtp") /= MD_SUCCESS) &
      error stop "MD_SavePointVTK"
    if (MD_SaveRodVTK(rod, "rod1.vtp") /= MD_SUCCESS) error stop "MD_SaveRodVTK"
    if (MD_SaveVTK(system, "lines.vtp") /= MD_SUCCESS) error stop "MD_SaveVTK"
    if (MD_ExternalWaveKinInit(system, count) /= MD_NON_IMPLEMENTED .or. count /= 0) &
      error stop "MD_ExternalWaveKinInit: not in moorsim"
    if (MD_ExternalWaveKinSet(system, v3, v3, 0.0_c_double) /= MD_NON_IMPLEMENTED) &
      error stop "MD_ExternalWaveKinSet: not in moorsim"
    if (c_associated(MD_GetWaves(system))) error stop "MD_GetWaves: no waves handle"
    if (MD_Close(system) /= MD_SUCCESS) error stop "MD_Close (bodies) failed"
  end subroutine bodies_and_rods

  logical function differ(p, q)
    real(c_double), intent(in) :: p(:), q(:)
    differ = maxval(abs(p - q)) > 0.0_c_double
  end function differ
end program moordyn_fortran_test
