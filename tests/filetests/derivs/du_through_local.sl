// Du(x) of a local: the store of x also stores its companions $x.du and $x.dv (∂(u·u)/∂u
// = u + u, ∂/∂v = 0), and the load of x reads them back; Du becomes the reloaded $x.du.
//! test ir derivatives,uniformity
surface du_through_local() {
    float x = u * u;
    Ci = Du(x);
}

//| # after derivatives
//| surface @du_through_local {
//|     local $x v.f32
//|     global readonly $u v.f32
//|     global $Ci v.v3
//|     local $x.du v.f32
//|     local $x.dv v.f32
//|
//|     %6 = const u.f32 1
//|     %10 = const u.f32 0
//|     %0 = load v.f32 $u
//|     %1 = load v.f32 $u
//|     %2 = fmul v.f32 %0, %1
//|     %7 = fmul v.f32 %6, %1
//|     %8 = fmul v.f32 %0, %6
//|     %9 = fadd v.f32 %7, %8
//|     store $x, %2
//|     store $x.du, %9
//|     store $x.dv, %10
//|     %3 = load v.f32 $x
//|     %11 = load v.f32 $x.du
//|     %12 = load v.f32 $x.dv
//|     %5 = splat v.v3 %11
//|     store $Ci, %5
//| }
//| # after uniformity
//| surface @du_through_local {
//|     global readonly $u v.f32
//|     global $Ci v.v3
//|
//|     %0 = load v.f32 $u
//|     %9 = fadd v.f32 %0, %0
//|     %5 = splat v.v3 %9
//|     store $Ci, %5
//| }
