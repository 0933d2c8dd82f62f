// A bump: P moves along N by a function of s, and calculatenormal(P) takes the derivative
// of the moved P (∂P/∂u = dPdu + ∂amp/∂u·N + amp·∂N/∂u, with ∂N/∂u from dNdu).
//! test ir
displacement bump_calculatenormal(float Km = 0.1) {
    float amp = Km * sin(s * 10);
    P += amp * N;
    N = calculatenormal(P);
}

//| displacement @bump_calculatenormal masked {
//|     param $Km u.f32 {
//|         %0 = const u.f32 0.1
//|         store $Km, %0
//|     }
//|     global readonly $s v.f32
//|     global $P v.v3
//|     global $N v.v3
//|     global readonly $dPdu v.v3
//|     global readonly $dPdv v.v3
//|     global readonly $dNdu v.v3
//|     global readonly $dNdv v.v3
//|     global readonly $dsdu v.f32
//|     global readonly $dsdv v.f32
//|     global readonly $dtdu v.f32
//|     global readonly $dtdv v.f32
//|
//|     %15 = load v.v3 $dPdu
//|     %16 = load v.v3 $dPdv
//|     %17 = load v.v3 $dNdu
//|     %18 = load v.v3 $dNdv
//|     %19 = load v.f32 $dsdu
//|     %20 = load v.f32 $dsdv
//|     %21 = load v.f32 $dtdu
//|     %22 = load v.f32 $dtdv
//|     %23 = const u.f32 0
//|     %24 = const u.f32 1
//|     %25 = fcmp.eq v.b %19, %23
//|     %26 = fcmp.eq v.b %20, %23
//|     %27 = and v.b %25, %26
//|     %28 = fcmp.eq v.b %21, %23
//|     %29 = and v.b %27, %28
//|     %30 = fcmp.eq v.b %22, %23
//|     %31 = and v.b %29, %30
//|     %32 = select v.f32 %31, %24, %19
//|     %1 = load u.f32 $Km
//|     %2 = load v.f32 $s
//|     %3 = const u.f32 10
//|     %4 = fmul v.f32 %2, %3
//|     %34 = fmul v.f32 %32, %3
//|     %35 = fmul v.f32 %20, %3
//|     %5 = call v.f32 @sin.f.f(%4)
//|     %36 = call v.f32 @cos.f.f(%4)
//|     %37 = fmul v.f32 %34, %36
//|     %39 = fmul v.f32 %35, %36
//|     %6 = fmul v.f32 %1, %5
//|     %40 = fmul v.f32 %1, %37
//|     %41 = fmul v.f32 %1, %39
//|     %7 = load v.v3 $P
//|     %9 = load v.v3 $N
//|     %10 = splat v.v3 %6
//|     %48 = splat v.v3 %40
//|     %49 = splat v.v3 %41
//|     %11 = fmul v.v3 %10, %9
//|     %50 = fmul v.v3 %48, %9
//|     %51 = fmul v.v3 %10, %17
//|     %52 = fadd v.v3 %50, %51
//|     %53 = fmul v.v3 %49, %9
//|     %54 = fmul v.v3 %10, %18
//|     %55 = fadd v.v3 %53, %54
//|     %12 = fadd v.v3 %7, %11
//|     %56 = fadd v.v3 %15, %52
//|     %57 = fadd v.v3 %16, %55
//|     store $P, %12
//|     %60 = cross v.v3 %56, %57
//|     store $N, %60
//| }
