// area(P) = |Du(P)·du × Dv(P)·dv|; Deriv(t, s) = Du(t)/Du(s) + Dv(t)/Dv(s), a zero
// denominator term being 0.
//! test ir derivatives
surface area_deriv() {
    Ci = area(P) + Deriv(t, s);
}

//| # after derivatives
//| surface @area_deriv {
//|     global $P v.v3
//|     global readonly $t v.f32
//|     global readonly $s v.f32
//|     global $Ci v.v3
//|     global readonly $dPdu v.v3
//|     global readonly $dPdv v.v3
//|     global readonly $du v.f32
//|     global readonly $dv v.f32
//|     global readonly $dsdu v.f32
//|     global readonly $dsdv v.f32
//|     global readonly $dtdu v.f32
//|     global readonly $dtdv v.f32
//|
//|     %7 = load v.v3 $dPdu
//|     %8 = load v.v3 $dPdv
//|     %9 = load v.f32 $du
//|     %12 = load v.f32 $dv
//|     %17 = load v.f32 $dsdu
//|     %18 = load v.f32 $dsdv
//|     %19 = load v.f32 $dtdu
//|     %20 = load v.f32 $dtdv
//|     %21 = const u.f32 0
//|     %22 = const u.f32 1
//|     %23 = fcmp.eq v.b %17, %21
//|     %24 = fcmp.eq v.b %18, %21
//|     %25 = and v.b %23, %24
//|     %26 = fcmp.eq v.b %19, %21
//|     %27 = and v.b %25, %26
//|     %28 = fcmp.eq v.b %20, %21
//|     %29 = and v.b %27, %28
//|     %30 = select v.f32 %29, %22, %17
//|     %31 = select v.f32 %29, %22, %20
//|     %0 = load v.v3 $P
//|     %10 = splat v.v3 %9
//|     %11 = fmul v.v3 %7, %10
//|     %13 = splat v.v3 %12
//|     %14 = fmul v.v3 %8, %13
//|     %15 = cross v.v3 %11, %14
//|     %16 = call v.f32 @length.f.v(%15)
//|     %2 = load v.f32 $t
//|     %3 = load v.f32 $s
//|     %32 = fdiv v.f32 %19, %30
//|     %33 = fdiv v.f32 %31, %18
//|     %34 = fadd v.f32 %32, %33
//|     %5 = fadd v.f32 %16, %34
//|     %6 = splat v.v3 %5
//|     store $Ci, %6
//| }
