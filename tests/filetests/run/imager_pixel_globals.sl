// Film-grain and vignette imagers of the BMRT and Aqsis collections read the pixel's
// position as s, t (and u, v, du, dv): imagers have them, and every backend agrees.
// At (0,0) of 13x7: s = u = 1/26, t = v = 1/14, so the vignette 1 - ((s-0.5)^2 + (t-0.5)^2)
// = 1 - (0.213018 + 0.183673) = 0.603309; alpha starts at 1, du·dv = 1/91.
//! test run
//! grid: 13x7
//! vars: Ci,Oi,alpha
//! at: 0,0 Oi = 0.603309, 0.603309, 0.603309 tol 1e-6
//! at: 0,0 alpha = 0.989011 tol 1e-6
imager imager_pixel_globals(float grain = 0.1) {
    float vignette = 1 - ((s - 0.5) * (s - 0.5) + (t - 0.5) * (t - 0.5));
    float n = noise(u * 64, v * 64) - 0.5;
    Ci = Ci * vignette + grain * n;
    Oi = vignette;
    alpha = alpha - du * dv;
}
