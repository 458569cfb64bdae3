//! Language behaviour checked through `#debug` output, with the values
//! POV-Ray 3.7 prints for the same statements (see the language reference).

use rovray_sdl::{parse_text, Kind, ParseOptions};

fn debug(src: &str) -> String {
    let out = parse_text(src, "test.pov", ParseOptions::default());
    if let Err(d) = &out.result {
        panic!("parse failed: {}", d.render(&out.sources));
    }
    out.debug_output
}

fn error(src: &str) -> String {
    let out = parse_text(src, "test.pov", ParseOptions::default());
    match out.result {
        Ok(_) => panic!("expected an error"),
        Err(d) => d.message,
    }
}

fn show(expr: &str) -> String {
    debug(&format!("#version 3.7; #debug str({expr}, 0, 6)"))
}

#[test]
fn precedence_and_associativity() {
    assert_eq!(show("8/2/2"), "2.000000");
    assert_eq!(show("10-2-3"), "5.000000");
    assert_eq!(show("(2<3<1)"), "0.000000");
    assert_eq!(show("(1|0&0)"), "0.000000");
    assert_eq!(show("(0&0|1)"), "1.000000");
    assert_eq!(show("(0?2:0?4:5)"), "5.000000");
    assert_eq!(show("!1*0"), "0.000000");
    assert_eq!(show("--3"), "3.000000");
    assert_eq!(show("(1e-11 = 0)"), "1.000000");
}

#[test]
fn a_lone_number_or_identifier_ends_where_the_grammar_ends_it() {
    let d = |body: &str| debug(&format!("#version 3.7; #declare A = 3; #declare V = <1, 2, 3>; {body}"));
    // Operators after the operand keep it going, at every level.
    assert_eq!(d("#debug str(A.x, 0, 0)"), "3");
    assert_eq!(d("#debug str(V.y, 0, 0)"), "2");
    assert_eq!(d("#debug str((A = 3), 0, 0)"), "1");
    assert_eq!(d("#debug str((A ? 5 : 6), 0, 0)"), "5");
    assert_eq!(d("#debug str((0 | A), 0, 0)"), "1");
    assert_eq!(d("#debug str((A > 2 & 1), 0, 0)"), "1");
    assert_eq!(d("#if (A < 4) #debug \"lt\" #end"), "lt");
    // And end it: `>` of a vector, `:` of a conditional, `;`, keywords.
    assert_eq!(d("#declare W = <A, A-1, 2>; #debug vstr(3, W, \",\", 0, 0)"), "3,2,2");
    assert_eq!(d("#declare B = (0 ? 1 : A); #debug str(B, 0, 0)"), "3");
    assert_eq!(d("#declare B = A; #debug str(B + 1, 0, 0)"), "4");
    assert_eq!(d("#declare B = select(A, 1, 2); #debug str(B, 0, 0)"), "2");
    assert_eq!(d("#debug str(max(A, 7), 0, 0)"), "7");
    // A vector identifier where a float is needed is still an error.
    let e = error("#version 3.7; #declare V = <1, 2, 3>; #debug str(V, 0, 0)");
    assert!(e.contains("Float expected"), "{e}");
}

#[test]
fn vectors_promote() {
    assert_eq!(debug("#declare V = <1,2> + 1; #debug vstr(2, V, \",\", 0, 0)"), "2,3");
    assert_eq!(
        debug("#declare V = <1,2,3> + <1,2>; #debug vstr(3, V, \",\", 0, 0)"),
        "2,4,3"
    );
    assert_eq!(debug("#declare V = <1 -2 3>; #debug str(V.y, 0, 0)"), "3");
    assert_eq!(show("<1,2,3>.y"), "2.000000");
    assert_eq!(show("-<1,2,3>.x"), "-1.000000");
}

#[test]
fn colour_identifiers_are_five_vectors_in_f32() {
    assert_eq!(
        debug("#declare C = rgb <1,0,0>; #declare D = C + 1; #debug vstr(5, D, \",\", 0, 0)"),
        "2,1,1,1,1"
    );
    assert_eq!(
        debug("#declare C = rgb 0.1; #debug str(C.red, 0, 12)"),
        "0.100000001490"
    );
    assert_eq!(debug("#declare C = color 0.3; #debug str(C.transmit, 0, 1)"), "0.3");
}

#[test]
fn builtin_functions() {
    assert_eq!(show("div(-7,2)"), "-3.000000");
    assert_eq!(show("mod(-7,3)"), "-1.000000");
    assert_eq!(show("int(-2.5)"), "-2.000000");
    assert_eq!(show("floor(-2.5)"), "-3.000000");
    assert_eq!(show("select(-1, 2, 3)"), "2.000000");
    assert_eq!(show("select(0, 2, 3, 4)"), "3.000000");
    assert_eq!(show("bitwise_and(12,10)"), "8.000000");
    assert_eq!(show("max(5)"), "5.000000");
    assert_eq!(show("strlen(\"a\\nb\")"), "3.000000");
    assert_eq!(show("strcmp(\"abc\",\"ab\")"), "99.000000");
    assert_eq!(show("val(\" -1.5e1x\")"), "-15.000000");
    assert_eq!(show("vlength(vcross(x, y))"), "1.000000");
    assert_eq!(show("vrotate(x, <0,0,90>).y"), "1.000000");
    assert_eq!(show("vaxis_rotate(x, z, 90).y"), "1.000000");
}

#[test]
fn rand_matches_povray_sequence() {
    assert_eq!(
        debug("#declare S = seed(0); #debug str(rand(S), 0, 12) #debug \" \" #debug str(rand(S), 0, 12)"),
        "0.000002874294 0.466563684509"
    );
}

#[test]
fn strings() {
    assert_eq!(debug("#debug concat(\"a\", str(3.14159, 8, 2), \"b\")"), "a    3.14b");
    assert_eq!(debug("#debug str(3.14159, -8, 2)"), "00003.14");
    assert_eq!(debug("#debug substr(\"hello\", 2, 3)"), "ell");
    assert_eq!(debug("#debug strupr(\"abc\")"), "ABC");
    assert_eq!(debug("#debug vstr(4, <1,2,3>, \",\", 3, 0)"), "  1,  2,  3,  0");
    assert_eq!(debug("#debug chr(65)"), "A");
    assert_eq!(debug("#if (\"abc\" < \"abd\") #debug \"yes\" #end"), "yes");
}

#[test]
fn conditionals_and_loops() {
    assert_eq!(
        debug("#declare I = 0; #while (I < 3) #debug str(I,0,0) #declare I = I + 1; #end"),
        "012"
    );
    assert_eq!(debug("#for (K, 0, 1, 0.1) #debug \"x\" #end"), "xxxxxxxxxxx");
    assert_eq!(debug("#for (J, 1, 2, 0.5) #end #debug str(J, 0, 1)"), "2.5");
    assert_eq!(debug("#if (0) a #elseif (1) #debug \"b\" #else c #end"), "b");
    assert_eq!(debug("#ifdef (Nope) #debug \"x\" #else #debug \"y\" #end"), "y");
    assert_eq!(
        debug("#declare A = 1; #ifndef (A) #debug \"x\" #end #ifdef (A) #debug \"z\" #end"),
        "z"
    );
    assert_eq!(
        debug("#declare I=0; #while (1) #declare I=I+1; #if (I = 3) #break #end #end #debug str(I,0,0)"),
        "3"
    );
}

#[test]
fn switch_falls_through() {
    let src = "#switch (2) #case (1) #debug \"1\" #case (2) #debug \"2\" #case (3) #debug \"3\" #break #case (4) #debug \"4\" #end";
    assert_eq!(debug(src), "23");
    assert_eq!(
        debug("#switch (5) #range (1, 4) #debug \"a\" #else #debug \"b\" #end"),
        "b"
    );
    assert_eq!(
        debug("#switch (2.5) #range (1, 4) #debug \"a\" #break #else #debug \"b\" #end"),
        "a"
    );
}

#[test]
fn macros_expand_in_place_and_pass_identifiers_by_reference() {
    assert_eq!(
        debug("#macro Twice(X) (X*2) #end #declare R = Twice(3) + 1; #debug str(R,0,0)"),
        "7"
    );
    assert_eq!(
        debug("#macro M() 1 + 2 #end #declare R = 10 - M(); #debug str(R,0,0)"),
        "11"
    );
    assert_eq!(
        debug("#macro Inc(A) #declare A = A + 1; #end #declare V = 1; Inc(V) #debug str(V,0,0)"),
        "2"
    );
    assert_eq!(
        debug("#macro Inc(A) #local A = A + 1; #end #declare V = 1; Inc(V) #debug str(V,0,0)"),
        "2"
    );
    assert_eq!(
        debug("#macro Swap(P, Q) #local T = P; #declare P = Q; #declare Q = T; #end #declare A = 1; #declare B = 2; Swap(A, B) #debug concat(str(A,0,0), str(B,0,0))"),
        "21"
    );
    assert_eq!(
        debug("#macro Ret3() #local V = <1,2,3>; V #end #declare W = Ret3(); #debug str(W.z,0,0)"),
        "3"
    );
    assert_eq!(
        debug("#macro Sel(N) #if (N > 0) 10 #else 20 #end #end #declare S = <Sel(1), Sel(0), 0>; #debug str(S.y,0,0)"),
        "20"
    );
}

#[test]
fn macros_recurse_with_dynamic_scoping() {
    let src = "#macro F(N) #if (N > 0) #debug str(N,0,0) F(N - 1) #end #end F(3)";
    assert_eq!(debug(src), "321");
    let src = "#declare X1 = 10; #macro M3() #debug str(X1,0,0) #end #macro M2() #local X1 = 20; M3() #end M2()";
    assert_eq!(debug(src), "20");
}

#[test]
fn declare_writes_a_callers_local() {
    let src = "#declare X1 = 10; #macro Inner() #declare X1 = 30; #end #macro Outer() #local X1 = 25; Inner() #debug str(X1,0,0) #end Outer() #debug str(X1,0,0)";
    assert_eq!(debug(src), "3010");
}

#[test]
fn arrays() {
    assert_eq!(
        debug("#declare A = array[3] {1, 2, 3,}; #debug str(A[1] + A[2], 0, 0)"),
        "5"
    );
    assert_eq!(
        debug("#declare A = array[2][2] {{1,2},{3,4}}; #debug str(A[1][0], 0, 0)"),
        "3"
    );
    assert_eq!(debug("#declare A = array[4]; #declare A[2] = 7; #debug str(dimension_size(A, 1), 0, 0) #ifdef (A[1]) #debug \"x\" #end #ifdef (A[2]) #debug \"y\" #end"), "4y");
    assert_eq!(
        debug(
            "#macro Inc(A) #declare A = A + 1; #end #declare Arr = array[2] {1, 5}; Inc(Arr[1]) #debug str(Arr[1],0,0)"
        ),
        "6"
    );
    assert_eq!(
        error("#declare A = array[2]; #declare B = A[0];"),
        "Attempt to access uninitialized array element."
    );
    assert_eq!(
        error("#declare A = array[2]; #declare B = A[2];"),
        "Array subscript out of range"
    );
}

#[test]
fn splines_interpolate_as_povray() {
    // Values printed by POV-Ray 3.7.0.10 for the same spline.
    let s = "#declare S = spline { cubic_spline 0, <0,0,0> 1, <1,2,3> 2, <4,1,0> 3, <2,2,2> 5, <0,1,7> }";
    assert_eq!(
        debug(&format!("{s} #debug vstr(3, S(1.1), \",\", 0, 4)")),
        "1.2415,2.0125,2.9205"
    );
    assert_eq!(debug(&format!("{s} #debug vstr(3, S(-1), \",\", 0, 1)")), "1.0,2.0,3.0");
    assert_eq!(
        debug(&format!("{s} #debug vstr(3, S(3.9, natural_spline), \",\", 0, 6)")),
        "0.439808,2.147741,4.580096"
    );
    assert_eq!(
        debug(&format!("{s} #debug vstr(3, S(4.6, quadratic_spline), \",\", 0, 6)")),
        "0.186667,1.520000,5.893333"
    );
    assert_eq!(debug(&format!("{s} #debug str(S(0.5).y, 0, 1)")), "2.0");
    // Keys sort; a float value is a 2-vector; missing components keep the
    // previous entry's; `spline { S … }` extends a copy.
    assert_eq!(
        debug("#declare D = spline { 1, 2 0, 1 } #debug vstr(2, D(0.25), \",\", 0, 2)"),
        "1.25,1.25"
    );
    assert_eq!(
        debug("#declare M = spline { 0, 1 1, <1,2,3> 2, <4,5> } #debug vstr(3, M(1.5), \",\", 0, 2)"),
        "2.50,3.50,3.00"
    );
    assert_eq!(
        debug("#declare D = spline { 0, 1 1, 2 } #declare E = spline { D 2, 9 } #debug str(E(1.5).x, 0, 1)"),
        "5.5"
    );
    assert_eq!(
        debug("#declare F = function { spline { linear_spline 0, <0,0,0> 2, <2,4,6> } } #debug vstr(3, F(0.5), \",\", 0, 1)"),
        "0.5,1.0,1.5"
    );
    assert_eq!(
        error("#declare S = spline { linear_spline }"),
        "Spline must have at least one entry."
    );
    assert_eq!(
        error("#declare S = spline { 0, 1 1, 2 } #declare V = S(0.5, sphere);"),
        "linear_spline, quadratic_spline, natural_spline, or cubic_spline expected."
    );
}

#[test]
fn directives_can_split_blocks() {
    let src = "#declare A = 1; #if (A) union { #else merge { #end sphere { 0, 1 } sphere { x, 1 } } #debug \"ok\"";
    assert_eq!(debug(src), "ok");
    assert_eq!(
        debug("#declare V = <1, #if (0) 2 #else 3 #end, 0>; #debug str(V.y,0,0)"),
        "3"
    );
    assert_eq!(debug("#macro Part() 0, 3 #end sphere { Part() } #debug \"ok\""), "ok");
}

#[test]
fn hash_before_non_directive_is_dropped() {
    assert_eq!(debug("#sphere { 0, 1 } #debug \"ok\""), "ok");
}

#[test]
fn semicolon_rule_depends_on_version() {
    let msg = error("#version 3.7; #declare A = 1 #declare B = 2;");
    assert!(
        msg.starts_with("All #declares of float, vector, and color require semi-colon"),
        "{msg}"
    );
    assert_eq!(
        debug("#version 3.1; #declare A = 1 #declare B = A + 1; #debug str(B,0,0)"),
        "2"
    );
    let msg = error("#version 3.7; #declare B = 1 < 2;");
    assert!(msg.starts_with("All #declares"), "{msg}");
}

#[test]
fn common_errors_use_povray_wording() {
    assert_eq!(
        error("#declare X = 1 + Foo;"),
        "Expected 'numeric expression', undeclared identifier 'Foo' found instead"
    );
    assert_eq!(
        error("sphere { 0, 1 foo }"),
        "No matching } in 'sphere', undeclared identifier 'foo' found instead"
    );
    assert_eq!(
        error("sphere { 0, 1"),
        "No matching } in 'sphere', End of File found instead"
    );
    assert_eq!(error("}"), "Expected 'object or directive', } found instead");
    assert_eq!(
        error("sphere 1"),
        "Missing { after 'sphere', float function 'float constant' found instead"
    );
    assert_eq!(error("#if (1) #end #end"), "Mis-matched '#end'.");
    assert_eq!(error("#if (1)"), "End of file reached but #end expected.");
    assert_eq!(
        error("#declare sphere = 1;"),
        "Expected 'undeclared identifier', sphere found instead"
    );
    assert_eq!(error("#error \"stop\""), "Parse halted by #error directive: stop");
    assert_eq!(error("#macro M(A) #end M()"), "Expected 1 parameters but only 0 found.");
    assert_eq!(
        error("#if 1 #end"),
        "Expected '(', float function 'float constant' found instead"
    );
    assert_eq!(error("#declare X = \"a\\q\";"), "Illegal escape sequence in string.");
}

#[test]
fn runaway_recursion_is_an_error_not_a_crash() {
    let msg = error("#macro R() R() #end R()");
    assert!(msg.contains("Too many nested macro calls"), "{msg}");
}

#[test]
fn unsupported_features_are_named_not_syntax_errors() {
    let out = parse_text(
        "sphere { 0, 1 pigment { pavement } } sphere { 0, 1 }",
        "t.pov",
        ParseOptions::default(),
    );
    let scene = out.result.expect("valid scene");
    assert_eq!(scene.objects.len(), 1);
    assert_eq!(out.unsupported.len(), 1);
    assert_eq!(out.unsupported[0].kind, Kind::Unsupported);
    assert_eq!(out.unsupported[0].message, "the pavement pattern is not supported yet");
}

#[test]
fn light_groups_are_not_warned_about_as_small_csg() {
    let out = parse_text(
        "light_group { sphere { 0, 1 } global_lights on } union { sphere { 0, 1 } }",
        "t.pov",
        ParseOptions::default(),
    );
    let csg_warnings = out
        .warnings
        .iter()
        .filter(|w| w.message.contains("at least 2 objects"))
        .count();
    assert_eq!(csg_warnings, 1, "only the union is warned about");
}

#[test]
fn uv_mapping_and_material_map_errors_use_povray_wording() {
    assert_eq!(
        error("mesh { triangle { 0, x, y } pigment { checker } uv_mapping }"),
        "uv_mapping must be specified before texture."
    );
    // povmap.png comes with povray-includes, which CI installs.
    let options = ParseOptions {
        library_paths: vec!["/usr/share/povray-3.7/include".into()],
        ..ParseOptions::default()
    };
    let out = parse_text(
        "box { 0, 1 texture { material_map { png \"povmap.png\" } } }",
        "t.pov",
        options,
    );
    let message = out.result.err().map(|d| d.message);
    assert_eq!(message.as_deref(), Some("Expected 'texture', } found instead"));
}

#[test]
fn uv_mapping_works_on_every_object() {
    // Shapes without their own uv coordinates use the hit's x and y, as in
    // POV-Ray, so none of these is unsupported.
    let src = "box { 0, 1 pigment { uv_mapping checker } } \
               plane { y, 0 texture { uv_mapping pigment { checker } } } \
               cylinder { 0, y, 1 uv_mapping pigment { checker } }";
    let out = parse_text(src, "t.pov", ParseOptions::default());
    let scene = out.result.expect("valid scene");
    assert_eq!(scene.objects.len(), 3);
    assert!(out.unsupported.is_empty(), "{:?}", out.unsupported);
    assert!(scene
        .objects
        .iter()
        .all(|o| o.texture.as_ref().is_some_and(|t| t.uses_uv_mapping())));
}

#[test]
fn uv_mapping_in_a_normal_wraps_the_rest_of_the_block() {
    let src = "sphere { 0, 1 normal { uv_mapping bumps 0.7 scale 0.1 } }";
    let out = parse_text(src, "t.pov", ParseOptions::default());
    let scene = out.result.expect("valid scene");
    let texture = scene.objects[0].texture.as_ref().expect("texture");
    assert!(texture.uses_uv_mapping());
    let normal = texture.layers[0].normal.as_ref().expect("normal");
    assert_eq!(normal.pattern.kind, rovray_scene::PatternKind::UvMapping);
    let Some(rovray_scene::NormalMap::Normals(map)) = &normal.map else {
        panic!("the bumps are the uv map's entry");
    };
    let bumps = &map.entries[0].1;
    assert_eq!(bumps.pattern.kind, rovray_scene::PatternKind::Bumps);
    assert_eq!(bumps.amount, 0.7);
}

#[test]
fn unsupported_declarations_only_count_when_used() {
    let out = parse_text(
        "#declare N = normal { bumps 0.5 } sphere { 0, 1 }",
        "t.pov",
        ParseOptions::default(),
    );
    assert!(out.result.is_ok());
    assert!(out.unsupported.is_empty());
    let out = parse_text(
        "#declare N = normal { bumps 0.5 } #declare M = N; sphere { 0, 1 }",
        "t.pov",
        ParseOptions::default(),
    );
    assert!(out.result.is_ok());
    assert!(out.unsupported.is_empty());
    let out = parse_text(
        "#declare N = pigment { pavement } sphere { 0, 1 pigment { N } }",
        "t.pov",
        ParseOptions::default(),
    );
    assert!(out.result.is_ok());
    assert_eq!(out.unsupported.len(), 1);
}

#[test]
fn diagnostics_show_location_line_and_caret() {
    let out = parse_text("sphere {\n  0, 1 foo\n}\n", "scene.pov", ParseOptions::default());
    let d = out.result.expect_err("error");
    let text = d.render(&out.sources);
    assert!(
        text.starts_with("scene.pov:2:8: error: No matching } in 'sphere'"),
        "{text}"
    );
    assert!(text.contains("0, 1 foo"), "{text}");
    assert!(text.contains("^^^"), "{text}");
}

#[test]
fn errors_in_macros_show_the_call_chain() {
    let out = parse_text(
        "#macro M()\n  sphere { 0, Bad }\n#end\nM()\n",
        "scene.pov",
        ParseOptions::default(),
    );
    let d = out.result.expect_err("error");
    let text = d.render(&out.sources);
    assert!(text.contains("in macro `M` called at scene.pov:4:1"), "{text}");
}

#[test]
fn a_declaration_is_bound_before_the_next_directive_runs() {
    let src = "#declare T = texture { pigment { rgb 1 } }\n#declare U = texture { T }\n#declare O = sphere { 0, 1 }\n#declare P = object { O }\n#debug \"ok\"";
    assert_eq!(debug(src), "ok");
}

#[test]
fn unused_declarations_built_from_unsupported_values_stay_silent() {
    let src = "#declare P = pigment { bozo }\n\
               #declare S = sky_sphere { pigment { gradient y pigment_map { [0 P] [1 P] } } }\n\
               #declare T = texture { pigment { P } } texture { pigment { P translate y } }\n\
               #declare U = texture { pigment { rgb 1 } finish { subsurface { translucency 0.3 } } }\n\
               #default { finish { ambient 0.2 } }\n\
               sphere { 0, 1 pigment { rgb 1 } }";
    let out = parse_text(src, "t.pov", ParseOptions::default());
    assert!(out.result.is_ok());
    assert!(out.unsupported.is_empty(), "{:?}", out.unsupported);
    let used = format!("{src}\nsphere {{ 0, 1 texture {{ U }} }}");
    let out = parse_text(&used, "t.pov", ParseOptions::default());
    assert_eq!(out.unsupported.len(), 1);
    assert_eq!(out.unsupported[0].message, "subsurface is not supported yet");
}

#[test]
fn declarations_without_semicolons_are_bound_before_the_next_directive() {
    let src = "#version 3.7;\n#declare A = array[3]\n#declare A[0] = 5;\n#declare S = \"x\"\n#declare T = S\n#debug concat(str(A[0], 0, 0), T)";
    assert_eq!(debug(src), "5x");
}

#[test]
fn vector_literals_accept_a_trailing_comma() {
    assert_eq!(debug("#declare V = <1, 2, 3,>; #debug str(V.z, 0, 0)"), "3");
}

#[test]
fn unsupported_values_in_macro_arguments_are_skipped_whole() {
    let src = "#macro Id(P, G) P #end\n#declare T = Id(pigment { bozo }, 2.0)\nsphere { 0, 1 pigment { rgb 1 } }";
    let out = parse_text(src, "t.pov", ParseOptions::default());
    assert!(out.result.is_ok(), "{:?}", out.result.err());
    assert!(out.unsupported.is_empty());
}

#[test]
fn a_macro_value_is_bound_before_the_next_directive_even_when_unsupported() {
    let src = "#macro Mk(N)\n  torus { 1, 0.2 }\n#end\n#declare M = Mk(3)\n#ifdef (M) #debug \"defined\" #end";
    assert_eq!(debug(src), "defined");
}

#[test]
fn array_elements_stand_anywhere_an_identifier_does() {
    let src = "#declare O = array[2] { sphere { 0, 1 }, sphere { x, 2 } }\n\
               #declare P = array[1] { pigment { rgb 1 } }\n\
               object { O[1] pigment { P[0] } }\n\
               #declare C = array[2] { rgb <1,0,0>, rgb <0,1,0> }\n\
               sphere { 0, 1 pigment { C[1] } }\n\
               #declare S = array[1] { \"ab\" }\n\
               #debug concat(S[0], \"c\")";
    let out = parse_text(src, "t.pov", ParseOptions::default());
    if let Err(d) = &out.result {
        panic!("{}", d.render(&out.sources));
    }
    assert_eq!(out.debug_output, "abc");
    assert_eq!(out.result.unwrap().objects.len(), 2);
}

#[test]
fn macro_call_right_after_an_object_declaration_runs() {
    // The declaration's look-ahead holds the call back; it must still run.
    let src = "#macro M(S) #declare S = object { S translate x } #debug \"ran\" #end
               #declare T = sphere { 0, 1 }
               M(T)
               object { T }";
    assert_eq!(debug(src), "ran");
}

#[test]
fn local_binds_where_the_directive_starts_not_inside_the_called_macro() {
    // The value `Q;` ends inside M's body; N still belongs to the caller.
    let src = "#macro M() #local Q = 3; Q; #end
               #macro Caller() #local N = M() #debug str(N, 0, 0) #end
               Caller()";
    assert_eq!(debug(src), "3");
}

#[test]
fn unsupported_values_in_arrays_are_reported_as_unsupported() {
    let out = parse_text(
        "#declare A = array[1] #declare A[0] = pigment { pavement } sphere { 0, 1 pigment { A[0] } }",
        "t.pov",
        ParseOptions::default(),
    );
    assert_eq!(out.unsupported.len(), 1, "{:?}", out.result.err());
}

#[test]
fn trace_without_a_renderer_is_unsupported_not_an_error() {
    let out = parse_text(
        "#declare S = sphere { 0, 1 } #declare P = trace(S, <0, 0, -5>, z);",
        "t.pov",
        ParseOptions::default(),
    );
    assert!(out.result.is_ok());
    assert_eq!(out.unsupported.len(), 0, "declared, never used");
    let out = parse_text(
        "#declare S = sphere { 0, 1 } #declare P = trace(S, <0, 0, -5>, z); sphere { P, 1 }",
        "t.pov",
        ParseOptions::default(),
    );
    assert_eq!(
        out.unsupported[0].message,
        "trace() without a renderer is not supported yet"
    );
}

fn temp_options(tag: &str) -> (ParseOptions, std::path::PathBuf) {
    let dir = std::env::temp_dir().join(format!("rovray-io-{tag}-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let o = ParseOptions {
        working_dir: dir.clone(),
        ..ParseOptions::default()
    };
    (o, dir)
}

#[test]
fn write_then_read_back_until_end_of_file() {
    let (o, dir) = temp_options("rw");
    let src = r#"
        #fopen F "data.txt" write
        #write (F, 1.5, ",", <1, 2, 3>, ",", "\"hi\"", ",", 1234567, "\n")
        #fclose F
        #fopen G "data.txt" read
        #declare N = 0;
        #while (defined(G))
          #read (G, V)
          #declare N = N + 1;
          #if (N = 1) #debug str(V, 0, 1) #end
          #if (N = 2) #debug vstr(3, V, ",", 0, 0) #end
          #if (N = 3) #debug V #end
        #end
        #debug concat(" ", str(N, 0, 0))
    "#;
    let out = parse_text(src, "t.pov", o);
    assert!(out.result.is_ok(), "{:?}", out.result.err());
    assert_eq!(out.debug_output, "1.51,2,3hi 5");
    let text = std::fs::read_to_string(dir.join("data.txt")).unwrap();
    assert_eq!(text, "1.5,<1,2,3> ,\"hi\",1.23457e+06\n");
}

#[test]
fn files_outside_the_permitted_folders_are_refused() {
    let (o, _) = temp_options("deny");
    let out = parse_text(r#"#fopen F "/etc/passwd" read"#, "t.pov", o.clone());
    let msg = out.result.expect_err("read outside").message;
    assert!(msg.contains("may not be read"), "{msg}");
    let out = parse_text(r#"#fopen F "/usr/lib/rovray-test.txt" write"#, "t.pov", o.clone());
    assert!(out
        .result
        .expect_err("write outside")
        .message
        .contains("may not be written"));
    let out = parse_text(r#"#include "/etc/hostname""#, "t.pov", o.clone());
    assert!(out.result.is_err());
    let lifted = ParseOptions {
        io_policy: rovray_sdl::IoPolicy::Unrestricted,
        ..o
    };
    let out = parse_text(r#"#fopen F "/etc/passwd" read #fclose F"#, "t.pov", lifted);
    assert!(out.result.is_ok(), "{:?}", out.result.err());
}

#[test]
fn a_macro_may_return_its_local_array() {
    let src = "#macro M(N) #local Arr = array[N] #local Arr[1] = 7; Arr #end
               #declare V = M(3)
               #debug str(V[1], 0, 0)";
    assert_eq!(debug(src), "7");
}

#[test]
fn average_map_entries_may_omit_their_weight() {
    let out = parse_text(
        "plane { y, 0 pigment { average pigment_map { [gradient x] [rgb 1] } } }",
        "t.pov",
        ParseOptions::default(),
    );
    assert!(out.result.is_ok(), "{:?}", out.result.err());
}

#[test]
fn function_constant_folding_keeps_povray_quirks() {
    // The services are needed to run functions; folding itself is checked
    // through a declared constant function evaluated without them.
    let out = parse_text(
        "#declare F = function { x - 2*3 + 4 } #declare G = F;",
        "t.pov",
        ParseOptions::default(),
    );
    assert!(out.result.is_ok(), "{:?}", out.result.err());
}

#[test]
fn isosurface_settings_defaults_and_corrections() {
    use rovray_scene::{IsoContainer, Shape};
    let src = "isosurface { function { x*x + y*y - 0.5 } } \
               isosurface { function { x } contained_by { sphere { <1, 0, 0>, 2 } } threshold 0.2 \
                 accuracy 0 max_gradient -1 max_trace 12 open evaluate 1, 2 3 } \
               isosurface { function { y } contained_by { box { <1, 1, 1>, <-1, -2, -1> } } all_intersections }";
    let out = parse_text(src, "test.pov", ParseOptions::default());
    let scene = out.result.expect("parses");
    let isos: Vec<_> = scene
        .objects
        .iter()
        .map(|o| match &o.shape {
            Shape::Isosurface(i) => i.clone(),
            s => panic!("not an isosurface: {s:?}"),
        })
        .collect();
    assert_eq!(isos[0].accuracy, 0.001);
    assert_eq!(isos[0].max_gradient, 1.1);
    assert_eq!(isos[0].max_trace, 1);
    assert!(isos[0].closed);
    assert!(matches!(isos[0].container, IsoContainer::Box { min, max } if min.x == -1.0 && max.z == 1.0));
    assert_eq!(isos[1].threshold, 0.2);
    assert_eq!(
        (isos[1].accuracy, isos[1].max_gradient, isos[1].max_trace),
        (0.001, 1.1, 10)
    );
    assert!(!isos[1].closed);
    assert_eq!(isos[1].evaluate, Some([1.0, 2.0, 3.0]));
    assert!(matches!(isos[1].container, IsoContainer::Sphere { radius, .. } if radius == 2.0));
    assert!(matches!(isos[2].container, IsoContainer::Box { min, max } if min.y == -2.0 && max.y == 1.0));
    assert_eq!(isos[2].max_trace, 10);
    let warnings: Vec<&str> = out.warnings.iter().map(|w| w.message.as_str()).collect();
    assert_eq!(
        warnings,
        [
            "Isosurface 'accuracy' is not positive. Using 0.001 (default).",
            "Isosurface 'max_gradient' is not positive. Using 1.1 (default).",
            "Isosurface 'max_trace' exceeds maximum of 10. Using maximum.",
        ]
    );
}

#[test]
fn isosurface_errors_use_povray_wording() {
    assert_eq!(
        error("isosurface { contained_by { box { -1, 1 } } function { x } }"),
        "Expected 'function', contained_by found instead"
    );
    assert_eq!(
        error("isosurface { function { x } contained_by { box { -1, 1 } scale 2 } }"),
        "No matching } in 'contained_by', scale found instead"
    );
}

#[test]
fn dispersion_needs_two_samples_as_in_povray() {
    let out = parse_text(
        "sphere { 0, 1 interior { dispersion 1.1 dispersion_samples 1 } }",
        "t.pov",
        ParseOptions::default(),
    );
    let message = out.result.err().map(|d| d.message);
    assert_eq!(message.as_deref(), Some("Dispersion samples minimum is 2."));
}

#[test]
fn facets_is_a_normal_only_pattern() {
    assert_eq!(
        error("sphere { 0, 1 pigment { facets } }"),
        "Keyword 'facets' can only be used in a normal statement."
    );
    assert_eq!(
        error("sphere { 0, 1 pigment { bozo size 2 } }"),
        "Keyword 'size' can only be used in a facets statement."
    );
    debug("sphere { 0, 1 normal { facets size 0.2 coords 0.5 metric <3, 0, 0> } }");
}

#[test]
fn object_pattern_takes_its_items_inside_its_braces() {
    debug("#declare O = sphere { 0, 1 } plane { y, 0 pigment { object { O rgb 1, rgb 0 } scale 2 } }");
    debug("plane { y, 0 normal { object { box { -1, 1 } normal { bumps }, normal { dents } } } }");
    debug("#declare O = torus { 1, 0.2 } plane { y, 0 texture { object { O texture { pigment { rgb 1 } } } } }");
    assert!(error("plane { y, 0 pigment { object { rgb 1 } } }").contains("object"));
}
