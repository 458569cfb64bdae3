//! Expressions re-read by loops are compiled once they have been read (see
//! the parser's `expr_cache.rs`): a loop gives the output, warnings and
//! errors its body gives written out once per iteration, where nothing is
//! compiled (no loop has gone round).

use rovray_sdl::{parse_text, ParseOptions};

/// `#debug` output, warning messages, and the error's message and line.
fn run(src: &str) -> (String, Vec<String>, Option<(String, usize)>) {
    let out = parse_text(src, "test.pov", ParseOptions::default());
    let warnings = out.warnings.iter().map(|w| w.message.clone()).collect();
    let error = out.result.err().map(|d| {
        let line = out.sources.get(d.span.file).line_col(d.span.start).0;
        (d.message.clone(), line)
    });
    (out.debug_output, warnings, error)
}

/// The scene with `body` in a `#while` loop of `n` iterations over `I`, and
/// with `body` written out `n` times instead (each copy after `#declare I =
/// k;`), each copy on the same lines as the loop's so that errors name
/// the same line.
fn looped_and_unrolled(head: &str, body: &str, n: usize) -> (String, String) {
    let looped = format!("{head}\n#declare I = 0;\n#while (I < {n})\n{body}\n#declare I = I + 1;\n#end\n");
    let mut unrolled = format!("{head}\n");
    for k in 0..n {
        unrolled += &format!("#declare I = {k}; {}\n", body.replace('\n', " "));
    }
    (looped, unrolled)
}

const BODY: &str = "#declare V = <rand(R) * 200 - 100, -I / 2, (I + 1) * 3>;
#declare C = <rand(R), rand(R), rand(R), 0.5, 0.25,>;
#declare B = (I >= 3) + !(I = 2) * 2 - (V.x < 0) + (I <= 1) * (I != 4);
#declare S = S + V.y * 2 + I / (I - 3) + M(I) - +-I;
#declare W = <I, -(I * 2), 1> * <2, 3, 4> / <1, 2, I - 2>;
#declare F = sin(I * pi / 7) + cos(I) * sqrt(I + 1) - pow(2, I) / max(1, I, 3) + min(I, 2) + mod(I + 7, 3) + int(I / 2) + abs(-I) + degrees(radians(I)) + atan2(I, 2) + select(I - 2, 1, 2, 3) + (clock + 1) * acos(I / 3);
#declare G = x * I + y * 2 - z + t + (I > 2) * u;
#debug concat(vstr(3, V, \",\", 0, 6), \" \", vstr(5, C, \",\", 0, 6), \" \", str(B, 0, 3), \" \", str(S, 0, 6), \" \", vstr(3, W, \",\", 0, 3), \" \", str(F, 0, 9), \" \", vstr(4, G, \",\", 0, 3), \"\\n\")";

#[test]
fn a_loop_gives_what_its_body_written_out_gives() {
    let head = "#version 3.7;\n#declare R = seed(11);\n#declare S = 0;\n#macro M(A) (A * 2) #end";
    let (looped, unrolled) = looped_and_unrolled(head, BODY, 6);
    let a = run(&looped);
    let b = run(&unrolled);
    assert_eq!(a.2, None, "{:?}", a.2);
    assert_eq!(a.0, b.0);
    assert_eq!(a.0.lines().count(), 6);
    // Two divisions by zero (I = 3, and W's at I = 2) and two arguments
    // of acos out of its domain (I = 4, 5), as often as written out.
    assert_eq!(a.1, b.1);
    assert_eq!(a.1.iter().filter(|w| w.contains("Divide by zero")).count(), 2);
    assert_eq!(a.1.iter().filter(|w| w.contains("Domain error in acos")).count(), 2);
}

#[test]
fn an_identifier_that_changes_kind_is_read_anew() {
    // X goes from a float to a vector (both numeric: the compiled form
    // serves) and then to a string, where the product is an error.
    let head = "#version 3.7;\n#declare X = 2;";
    let body = "#declare Y = X * 3 + 1;
#declare Z = Y + <0, 0, 0>;
#debug concat(vstr(3, Z, \",\", 0, 3), \"\\n\")
#if (I = 1) #declare X = <1, 2, 3>; #end
#if (I = 2) #declare X = \"s\"; #end";
    let (looped, unrolled) = looped_and_unrolled(head, body, 5);
    let a = run(&looped);
    let b = run(&unrolled);
    assert_eq!(a.0, b.0);
    assert_eq!(a.0, "7.000,7.000,7.000\n7.000,7.000,7.000\n4.000,7.000,10.000\n");
    let (message, line) = a.2.expect("a string times a number fails");
    assert_eq!(message, b.2.expect("the same without a loop").0);
    assert_eq!(line, 5, "the line of `#declare Y = X * 3 + 1`");
}

#[test]
fn errors_in_a_compiled_expression_are_the_evaluators() {
    // A random stream that does not exist, on the third iteration; a
    // vector where a component must be a float, on the fourth.
    let head = "#version 3.7;\n#declare R = seed(1);\n#declare G = R;";
    let body = "#declare A = <rand(G) * 2, 1, 3>;
#if (I = 1) #declare G = 5; #end";
    let (looped, unrolled) = looped_and_unrolled(head, body, 4);
    let (a, b) = (run(&looped), run(&unrolled));
    assert_eq!(a.2, Some(("Illegal random number generator.".to_string(), 6)));
    assert_eq!(a.2.unwrap().0, b.2.unwrap().0);

    let head = "#version 3.7;";
    let body = "#declare Q = 2 * sqrt(2 - I) + 1;";
    let (looped, unrolled) = looped_and_unrolled(head, body, 4);
    let (a, b) = (run(&looped), run(&unrolled));
    assert_eq!(a.2, Some(("sqrt of negative number -1.000000".to_string(), 4)));
    assert_eq!(b.2.unwrap().0, "sqrt of negative number -1.000000");

    let head = "#version 3.7;\n#declare P = 1;";
    let body = "#declare A = <P * 2, 1, 3>;
#if (I = 2) #declare P = <1, 1, 1>; #end";
    let (looped, unrolled) = looped_and_unrolled(head, body, 4);
    let (a, b) = (run(&looped), run(&unrolled));
    let want = "Float expected but vector or color expression found.";
    assert_eq!(a.2, Some((want.to_string(), 5)));
    assert_eq!(b.2.unwrap().0, want);
}

#[test]
fn nested_loops_and_for_loops_count_as_written() {
    let src = "#version 3.7;
#declare R = seed(3);
#declare T = 0;
#for (J, 1, 4)
  #declare K = 0;
  #while (K < J * 2 - 1)
    #declare T = T + rand(R) * (J - K) / 2;
    #declare K = K + 1;
  #end
#end
#debug str(T, 0, 9)";
    let mut unrolled = String::from("#version 3.7;\n#declare R = seed(3);\n#declare T = 0;\n");
    for j in 1..=4 {
        for k in 0..(j * 2 - 1) {
            unrolled += &format!("#declare J = {j}; #declare K = {k}; #declare T = T + rand(R) * (J - K) / 2;\n");
        }
    }
    unrolled += "#debug str(T, 0, 9)";
    assert_eq!(run(src).0, run(&unrolled).0);
    assert!(!run(src).0.is_empty());
}

#[test]
fn a_very_long_expression_in_a_loop_is_read_as_written() {
    // 100,000 terms: a compiled tree that deep would exhaust the stack when
    // evaluated or dropped; the evaluator reads it in a loop.
    let terms = " + 1".repeat(100_000);
    let src = format!(
        "#version 3.7;\n#declare I = 0;\n#while (I < 3)\n#declare S = I{terms};\n#debug concat(str(S, 0, 0), \" \")\n#declare I = I + 1;\n#end"
    );
    assert_eq!(run(&src).0, "100000 100001 100002 ");
}

#[test]
fn the_nesting_limit_holds_for_compiled_expressions() {
    // The same expression, compiled where it is shallow, read again where
    // its parentheses pass the limit: the evaluator's error, as without a
    // loop before it.
    let tail = "#macro R() sphere { 0, (1) } #end\nR()\nunion { union { R() } }\n";
    let looped = format!("#version 3.7;\n#declare N = 0; #while (N < 1) #declare N = N + 1; #end\n{tail}");
    let plain = format!("#version 3.7;\n#declare N = 0; #declare N = N + 1;\n{tail}");
    let with_limit = |src: &str, max_nesting: usize| {
        let mut options = ParseOptions::default();
        options.limits.max_nesting = max_nesting;
        let out = parse_text(src, "test.pov", options);
        out.result.err().map(|d| {
            let (line, col) = out.sources.get(d.span.file).line_col(d.span.start);
            (d.message.clone(), line, col)
        })
    };
    let mut failed = 0;
    for max in 2..8 {
        let (a, b) = (with_limit(&looped, max), with_limit(&plain, max));
        assert_eq!(a, b, "--max-nesting {max}");
        failed += a.is_some() as usize;
    }
    assert!(failed > 0 && failed < 6, "some limit must stop the second call only");
}
