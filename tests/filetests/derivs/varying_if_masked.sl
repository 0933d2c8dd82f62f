// Companion stores sit beside the stores they follow, so the mask pass masks them the same
// way: each side of the varying if writes $x.du under its own mask.
//! test ir mask
surface varying_if_masked() {
    float x = 0;
    if (u > 0.5)
        x = u * u;
    else
        x = 3 * u;
    Ci = Du(x);
}

//| # after mask
//| surface @varying_if_masked masked {
//|     global readonly $u v.f32
//|     global $Ci v.v3
//|     local $x.du v.f32
//|
//|     %21 = mask.entry v.b
//|     %13 = const u.f32 0
//|     store $x.du, %13
//|     %1 = load v.f32 $u
//|     %2 = const u.f32 0.5
//|     %3 = fcmp.gt v.b %1, %2
//|     %22 = mask.and v.b %21, %3
//|     %23 = mask.andnot v.b %21, %3
//|     %24 = any u.b %22
//|     if %24 {
//|         %17 = fadd v.f32 %1, %1
//|         store $x.du, %17, mask %22
//|     }
//|     %25 = any u.b %23
//|     if %25 {
//|         %7 = const u.f32 3
//|         store $x.du, %7, mask %23
//|     }
//|     %19 = load v.f32 $x.du
//|     %12 = splat v.v3 %19
//|     store $Ci, %12
//| }
