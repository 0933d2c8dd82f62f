// A texture bump: the looked-up height is differentiated too, by forward differences of
// the four-corner lookup with every corner moved along ∂(s, t)/∂u (then ∂/∂v).
//! test ir derivatives
displacement texture_bump(string map = "") {
    P += float texture(map, s, t) * N;
    N = calculatenormal(P);
}

//| # after derivatives
//| displacement @texture_bump {
//|     param $map u.str {
//|         %0 = const u.str ""
//|         store $map, %0
//|     }
//|     global $P v.v3
//|     global readonly $s v.f32
//|     global readonly $t v.f32
//|     global $N v.v3
//|     local $P.du v.v3
//|     local $P.dv v.v3
//|     local $N.du v.v3
//|     local $N.dv v.v3
//|     global readonly $dPdu v.v3
//|     global readonly $dPdv v.v3
//|     global readonly $dNdu v.v3
//|     global readonly $dNdv v.v3
//|     global readonly $dsdu v.f32
//|     global readonly $dsdv v.f32
//|     global readonly $dtdu v.f32
//|     global readonly $dtdv v.f32
//|     global readonly $du v.f32
//|     global readonly $dv v.f32
//|
//|     %12 = load v.v3 $dPdu
//|     store $P.du, %12
//|     %13 = load v.v3 $dPdv
//|     store $P.dv, %13
//|     %14 = load v.v3 $dNdu
//|     store $N.du, %14
//|     %15 = load v.v3 $dNdv
//|     store $N.dv, %15
//|     %18 = load v.f32 $dsdu
//|     %19 = load v.f32 $dsdv
//|     %20 = load v.f32 $dtdu
//|     %21 = load v.f32 $dtdv
//|     %22 = const u.f32 0
//|     %23 = const u.f32 1
//|     %24 = fcmp.eq v.b %18, %22
//|     %25 = fcmp.eq v.b %19, %22
//|     %26 = and v.b %24, %25
//|     %27 = fcmp.eq v.b %20, %22
//|     %28 = and v.b %26, %27
//|     %29 = fcmp.eq v.b %21, %22
//|     %30 = and v.b %28, %29
//|     %31 = select v.f32 %30, %23, %18
//|     %32 = select v.f32 %30, %23, %21
//|     %33 = load v.f32 $du
//|     %37 = load v.f32 $dv
//|     %112 = const u.v3 (0, 0, 0)
//|     %1 = load v.v3 $P
//|     %16 = load v.v3 $P.du
//|     %17 = load v.v3 $P.dv
//|     %2 = load u.str $map
//|     %3 = load v.f32 $s
//|     %4 = load v.f32 $t
//|     %34 = fmul v.f32 %31, %33
//|     %35 = const u.f32 0.5
//|     %36 = fmul v.f32 %34, %35
//|     %38 = fmul v.f32 %19, %37
//|     %39 = const u.f32 0.5
//|     %40 = fmul v.f32 %38, %39
//|     %41 = fsub v.f32 %3, %40
//|     %42 = fadd v.f32 %3, %40
//|     %43 = fsub v.f32 %41, %36
//|     %44 = fadd v.f32 %41, %36
//|     %45 = fadd v.f32 %42, %36
//|     %46 = fsub v.f32 %42, %36
//|     %47 = fmul v.f32 %20, %33
//|     %48 = const u.f32 0.5
//|     %49 = fmul v.f32 %47, %48
//|     %50 = fmul v.f32 %32, %37
//|     %51 = const u.f32 0.5
//|     %52 = fmul v.f32 %50, %51
//|     %53 = fsub v.f32 %4, %52
//|     %54 = fadd v.f32 %4, %52
//|     %55 = fsub v.f32 %53, %49
//|     %56 = fadd v.f32 %53, %49
//|     %57 = fadd v.f32 %54, %49
//|     %58 = fsub v.f32 %54, %49
//|     %5 = call v.f32 @texture.f.sffffffff_p(%2, %43, %55, %44, %56, %45, %57, %46, %58) varying
//|     %59 = fmul v.f32 %31, %33
//|     %60 = fadd v.f32 %43, %59
//|     %61 = fmul v.f32 %20, %33
//|     %62 = fadd v.f32 %55, %61
//|     %63 = fmul v.f32 %31, %33
//|     %64 = fadd v.f32 %44, %63
//|     %65 = fmul v.f32 %20, %33
//|     %66 = fadd v.f32 %56, %65
//|     %67 = fmul v.f32 %31, %33
//|     %68 = fadd v.f32 %45, %67
//|     %69 = fmul v.f32 %20, %33
//|     %70 = fadd v.f32 %57, %69
//|     %71 = fmul v.f32 %31, %33
//|     %72 = fadd v.f32 %46, %71
//|     %73 = fmul v.f32 %20, %33
//|     %74 = fadd v.f32 %58, %73
//|     %75 = call v.f32 @texture.f.sffffffff_p(%2, %60, %62, %64, %66, %68, %70, %72, %74) varying
//|     %76 = fsub v.f32 %75, %5
//|     %77 = fdiv v.f32 %76, %33
//|     %78 = fmul v.f32 %19, %37
//|     %79 = fadd v.f32 %43, %78
//|     %80 = fmul v.f32 %32, %37
//|     %81 = fadd v.f32 %55, %80
//|     %82 = fmul v.f32 %19, %37
//|     %83 = fadd v.f32 %44, %82
//|     %84 = fmul v.f32 %32, %37
//|     %85 = fadd v.f32 %56, %84
//|     %86 = fmul v.f32 %19, %37
//|     %87 = fadd v.f32 %45, %86
//|     %88 = fmul v.f32 %32, %37
//|     %89 = fadd v.f32 %57, %88
//|     %90 = fmul v.f32 %19, %37
//|     %91 = fadd v.f32 %46, %90
//|     %92 = fmul v.f32 %32, %37
//|     %93 = fadd v.f32 %58, %92
//|     %94 = call v.f32 @texture.f.sffffffff_p(%2, %79, %81, %83, %85, %87, %89, %91, %93) varying
//|     %95 = fsub v.f32 %94, %5
//|     %96 = fdiv v.f32 %95, %37
//|     %6 = load v.v3 $N
//|     %97 = load v.v3 $N.du
//|     %98 = load v.v3 $N.dv
//|     %7 = splat v.v3 %5
//|     %99 = splat v.v3 %77
//|     %100 = splat v.v3 %96
//|     %8 = fmul v.v3 %7, %6
//|     %101 = fmul v.v3 %99, %6
//|     %102 = fmul v.v3 %7, %97
//|     %103 = fadd v.v3 %101, %102
//|     %104 = fmul v.v3 %100, %6
//|     %105 = fmul v.v3 %7, %98
//|     %106 = fadd v.v3 %104, %105
//|     %9 = fadd v.v3 %1, %8
//|     %107 = fadd v.v3 %16, %103
//|     %108 = fadd v.v3 %17, %106
//|     store $P, %9
//|     store $P.du, %107
//|     store $P.dv, %108
//|     %10 = load v.v3 $P
//|     %109 = load v.v3 $P.du
//|     %110 = load v.v3 $P.dv
//|     %111 = cross v.v3 %109, %110
//|     store $N, %111
//|     store $N.du, %112
//|     store $N.dv, %112
//| }
