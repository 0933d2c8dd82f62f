// An RSL 2 class shader is reported once and skipped whole; the shader after it checks.
//! test check
class layered(uniform float Kd = 0.8; output varying color o_diffuse = 0;)
{
    varying normal Nn = 0;
    public void begin() { Nn = normalize(N); }
    public void surface(output color Ci, Oi) { Ci = Kd * diffuse(Nn); }
}
surface after_class() { Ci = Cs; }

//! expect: "rsl2_class.sl", line 3: error: RSL 2 class shaders (PRMan 13.5 and later) are not supported
