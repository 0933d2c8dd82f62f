// An extern naming a global of another shader kind (Slim's generated functions declare
// `extern point P, Ps;` in surfaces too, and PRMan compiled them) is a warning while unused;
// a use of it is the error.
//! test check
surface extern_other_kinds_global()
{
    void position(output point Q) {
        extern point P, Ps;
        Q = P;
    }
    float lit() {
        extern color Cl;
        extern point Ps;
        return xcomp(Ps);
    }
    point Q;
    position(Q);
    Ci = color(Q) + lit();
}

//! expect: "extern_other_kinds_global.sl", line 8: function "position" - warning: extern "Ps" is not a global variable of surface shaders, only a use is an error
//! expect: "extern_other_kinds_global.sl", line 13: function "lit" - warning: extern "Ps" is not a global variable of surface shaders, only a use is an error
//! expect: "extern_other_kinds_global.sl", line 14: function "lit" - error: "Ps" is not a global variable of surface shaders
