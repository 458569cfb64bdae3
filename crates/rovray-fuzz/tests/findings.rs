//! What fuzzing found, each as a scene written out by hand: the renderer
//! must finish these, not hang or overflow its stack.

use rovray_render::RenderOptions;

fn render(src: &str) -> rovray_render::Image {
    let out = rovray_sdl::parse_text(src, "finding.pov", rovray_fuzz::fuzz_parse_options());
    let scene = match out.result {
        Ok(s) => s,
        Err(d) => panic!("{}", d.render(&out.sources)),
    };
    let opts = RenderOptions {
        width: 4,
        height: 3,
        alpha: false,
        antialias: None,
    };
    rovray_render::render(&scene, &opts, &|_, _| {}).image
}

#[test]
fn rays_through_thousands_of_transparent_surfaces_stop_without_overflow() {
    // Continued rays (relative ior 1) do not raise the trace level, so only
    // the nesting cap ends this ray; it used to overflow the stack.
    let src = "camera { location -z look_at 0 }\n\
               #for (I, 0, 3999) box { <-1, -1, I / 100>, <1, 1, I / 100 + 0.001> pigment { rgbt 1 } } #end";
    let img = render(src);
    assert_eq!(img.pixels.len(), 12);
}

#[test]
fn ray_trees_that_branch_without_losing_weight_stop_at_the_ray_budget() {
    // Each surface both reflects and transmits everything: the tree's
    // weights never fall below adc_bailout, and continued rays do not
    // raise the trace level, so it has about C(108, 8) rays; it used to
    // run for days.
    let src = "camera { location -z look_at 0 }\n\
               global_settings { max_trace_level 8 }\n\
               #for (I, 0, 99) plane { z, I / 10 pigment { rgbt 1 } finish { reflection 1 } } #end";
    let img = render(src);
    assert_eq!(img.pixels.len(), 12);
}
