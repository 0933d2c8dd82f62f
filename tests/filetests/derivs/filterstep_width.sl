// 2-argument filterstep becomes the 3-argument form around x with width
// w = |Du(x)·du| + |Dv(x)·dv|; the "width" parameter still multiplies it at run time.
// s has the default parameterization here (no dsdu … in the batch: ∂s/∂u = 1).
//! test ir
surface filterstep_width(float edge = 0.5) {
    Ci = filterstep(edge, s, "width", 2);
}

//| surface @filterstep_width masked {
//|     param $edge u.f32 {
//|         %0 = const u.f32 0.5
//|         store $edge, %0
//|     }
//|     global readonly $s v.f32
//|     global $Ci v.v3
//|     global readonly $dsdu v.f32
//|     global readonly $dsdv v.f32
//|     global readonly $dtdu v.f32
//|     global readonly $dtdv v.f32
//|     global readonly $du v.f32
//|     global readonly $dv v.f32
//|
//|     %7 = load v.f32 $dsdu
//|     %8 = load v.f32 $dsdv
//|     %9 = load v.f32 $dtdu
//|     %10 = load v.f32 $dtdv
//|     %11 = const u.f32 0
//|     %12 = const u.f32 1
//|     %13 = fcmp.eq v.b %7, %11
//|     %14 = fcmp.eq v.b %8, %11
//|     %15 = and v.b %13, %14
//|     %16 = fcmp.eq v.b %9, %11
//|     %17 = and v.b %15, %16
//|     %18 = fcmp.eq v.b %10, %11
//|     %19 = and v.b %17, %18
//|     %20 = select v.f32 %19, %12, %7
//|     %22 = load v.f32 $du
//|     %25 = load v.f32 $dv
//|     %1 = load u.f32 $edge
//|     %2 = load v.f32 $s
//|     %3 = const u.str "width"
//|     %4 = const u.f32 2
//|     %23 = fmul v.f32 %20, %22
//|     %24 = call v.f32 @abs.f.f(%23)
//|     %26 = fmul v.f32 %8, %25
//|     %27 = call v.f32 @abs.f.f(%26)
//|     %28 = fadd v.f32 %24, %27
//|     %29 = const u.f32 0.5
//|     %30 = fmul v.f32 %28, %29
//|     %31 = fsub v.f32 %2, %30
//|     %32 = fadd v.f32 %2, %30
//|     %5 = call v.f32 @filterstep.f.fff_p(%1, %31, %32, %3, %4)
//|     %6 = splat v.v3 %5
//|     store $Ci, %6
//| }
