// RSL 2 object types and method calls: one error each, and no cascade from their uses.
//! test check
surface rsl2_objects(string texname = "") {
    filterregion fr;
    fr->calculate2d(s, t);
    shader lights[4];
    Ci = texture(texname, fr) + color(lights[0]->intensity());
}

//! expect: "rsl2_objects.sl", line 4: error: unknown type "filterregion" (RSL 2, PRMan 13.5 and later: not supported)
//! expect: "rsl2_objects.sl", line 5: error: method calls (->, RSL 2 shader objects) are not supported
//! expect: "rsl2_objects.sl", line 6: error: unknown type "shader" (RSL 2, PRMan 13.5 and later: not supported)
//! expect: "rsl2_objects.sl", line 7: error: method calls (->, RSL 2 shader objects) are not supported
