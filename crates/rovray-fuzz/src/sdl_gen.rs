//! A grammar-aware generator: turns fuzzer bytes into a syntactically valid
//! scene (camera, lights, objects, CSG, textures, declarations, loops,
//! conditionals and macros), so that fuzzing reaches the evaluator's and
//! renderer's depths instead of stopping at the first syntax error.

use arbitrary::{Result, Unstructured};
use std::fmt::Write;

/// Recursion budget for nested objects and expressions.
const MAX_DEPTH: u32 = 4;

/// Writes one whole scene.
pub fn scene(u: &mut Unstructured) -> Result<String> {
    let mut g = Gen {
        u,
        out: String::new(),
        floats: 0,
        objects: 0,
        macros: 0,
    };
    g.scene()?;
    Ok(g.out)
}

struct Gen<'a, 'b> {
    u: &'a mut Unstructured<'b>,
    out: String,
    /// Float variables F0… declared so far.
    floats: u32,
    /// Object variables O0… declared so far.
    objects: u32,
    /// Macros M0… (one float parameter, expanding to an object).
    macros: u32,
}

/// Numbers that matter to geometry: zero, signs, small and large magnitudes.
const SPECIAL: [&str; 10] = ["0", "1", "-1", "0.5", "2", "1e-6", "1e6", "-0.001", "10", "3.7"];

impl Gen<'_, '_> {
    fn w(&mut self, s: &str) {
        self.out.push_str(s);
    }

    fn pick(&mut self, n: u32) -> Result<u32> {
        self.u.int_in_range(0..=n - 1)
    }

    fn scene(&mut self) -> Result<()> {
        if self.u.ratio(1, 3)? {
            self.w("#version 3.7;\n");
        }
        if self.u.ratio(1, 2)? {
            self.w("global_settings { assumed_gamma 1 ");
            if self.u.ratio(1, 2)? {
                let l = self.pick(12)?;
                let _ = write!(self.out, "max_trace_level {} ", l + 1);
            }
            self.w("}\n");
        }
        self.camera()?;
        let lights = self.pick(3)? + 1;
        for _ in 0..lights {
            self.light()?;
        }
        let items = self.pick(8)? + 1;
        for _ in 0..items {
            self.item(0)?;
        }
        Ok(())
    }

    fn camera(&mut self) -> Result<()> {
        const KINDS: [&str; 6] = [
            "",
            "orthographic",
            "fisheye",
            "panoramic",
            "ultra_wide_angle",
            "spherical",
        ];
        let k = KINDS[self.pick(KINDS.len() as u32)? as usize];
        let _ = write!(self.out, "camera {{ {k} location ");
        self.vector(0)?;
        self.w(" look_at ");
        self.vector(0)?;
        if self.u.ratio(1, 4)? {
            let a = self.pick(170)? + 5;
            let _ = write!(self.out, " angle {a}");
        }
        self.w(" }\n");
        Ok(())
    }

    fn light(&mut self) -> Result<()> {
        self.w("light_source { ");
        self.vector(0)?;
        self.w(" rgb ");
        self.vector(1)?;
        match self.pick(5)? {
            0 => self.w(" spotlight point_at 0 radius 10 falloff 20"),
            1 => self.w(" parallel point_at 0"),
            2 => self.w(" area_light x, y, 2, 2 adaptive 1"),
            3 => self.w(" shadowless"),
            _ => {}
        }
        self.w(" }\n");
        Ok(())
    }

    /// A statement: an object, a declaration, a loop, a conditional or a macro.
    fn item(&mut self, depth: u32) -> Result<()> {
        // Names are declared only at the top level, where they always run,
        // so that every later use refers to something declared.
        let choice = match depth {
            0 => self.pick(7)?,
            1 => [0, 1, 4, 5][self.pick(4)? as usize],
            _ => 0,
        };
        match choice {
            0 | 1 => {
                self.object(depth)?;
                self.w("\n");
            }
            2 => {
                let n = self.floats;
                self.floats += 1;
                let _ = write!(self.out, "#declare F{n} = ");
                self.float(depth)?;
                self.w(";\n");
            }
            3 => {
                let n = self.objects;
                let _ = write!(self.out, "#declare O{n} = ");
                self.object(depth)?;
                self.objects += 1;
                let _ = writeln!(self.out, "\nobject {{ O{n} translate x }}");
            }
            4 => {
                let count = self.pick(4)?;
                let _ = writeln!(self.out, "#for (I{depth}, 0, {count})");
                self.item(depth + 1)?;
                self.w("#end\n");
            }
            5 => {
                self.w("#if (");
                self.float(depth)?;
                self.w(")\n");
                self.item(depth + 1)?;
                if self.u.ratio(1, 2)? {
                    self.w("#else\n");
                    self.item(depth + 1)?;
                }
                self.w("#end\n");
            }
            _ => {
                let n = self.macros;
                let _ = writeln!(self.out, "#macro M{n}(A)");
                self.object(depth + 1)?;
                self.w("\n#end\n");
                self.macros += 1;
                let _ = write!(self.out, "M{n}(");
                self.float(depth)?;
                self.w(")\n");
            }
        }
        Ok(())
    }

    fn float(&mut self, depth: u32) -> Result<()> {
        let leaf = depth >= MAX_DEPTH || self.u.ratio(1, 2)?;
        if leaf {
            return match self.pick(4)? {
                0 if self.floats > 0 => {
                    let n = self.pick(self.floats)?;
                    let _ = write!(self.out, "F{n}");
                    Ok(())
                }
                1 => {
                    let s = SPECIAL[self.pick(SPECIAL.len() as u32)? as usize];
                    self.w(s);
                    Ok(())
                }
                _ => {
                    let v = self.u.int_in_range(-400..=400)? as f64 / 40.0;
                    let _ = write!(self.out, "{v}");
                    Ok(())
                }
            };
        }
        match self.pick(6)? {
            0 => {
                const OPS: [&str; 9] = ["+", "-", "*", "/", "<", ">", "=", "&", "|"];
                let op = OPS[self.pick(OPS.len() as u32)? as usize];
                self.w("(");
                self.float(depth + 1)?;
                let _ = write!(self.out, " {op} ");
                self.float(depth + 1)?;
                self.w(")");
            }
            1 => {
                const FNS: [&str; 10] = [
                    "sin", "cos", "sqrt", "abs", "exp", "log", "floor", "int", "atan", "degrees",
                ];
                let f = FNS[self.pick(FNS.len() as u32)? as usize];
                // sqrt and log of negative numbers are errors, as in POV-Ray.
                let (open, close) = if f == "sqrt" || f == "log" {
                    ("(abs(", ") + 1)")
                } else {
                    ("(", ")")
                };
                let _ = write!(self.out, "{f}{open}");
                self.float(depth + 1)?;
                self.w(close);
            }
            2 => {
                const FNS: [&str; 5] = ["pow", "mod", "max", "min", "atan2"];
                let f = FNS[self.pick(FNS.len() as u32)? as usize];
                let _ = write!(self.out, "{f}(");
                self.float(depth + 1)?;
                self.w(", ");
                self.float(depth + 1)?;
                self.w(")");
            }
            3 => {
                self.w("vlength(");
                self.vector(depth + 1)?;
                self.w(")");
            }
            4 => {
                self.w("(");
                self.float(depth + 1)?;
                self.w(" ? ");
                self.float(depth + 1)?;
                self.w(" : ");
                self.float(depth + 1)?;
                self.w(")");
            }
            _ => {
                self.w("-");
                self.float(depth + 1)?;
            }
        }
        Ok(())
    }

    fn vector(&mut self, depth: u32) -> Result<()> {
        match self.pick(4)? {
            0 => {
                const NAMED: [&str; 4] = ["x", "y", "z", "-z"];
                let v = NAMED[self.pick(4)? as usize];
                self.w(v);
            }
            1 if depth < MAX_DEPTH => {
                self.w("vnormalize(");
                self.vector(depth + 1)?;
                self.w(" + <0.1, 0.2, 0.3>)");
            }
            _ => {
                self.w("<");
                self.float(depth + 1)?;
                self.w(", ");
                self.float(depth + 1)?;
                self.w(", ");
                self.float(depth + 1)?;
                self.w(">");
            }
        }
        Ok(())
    }

    fn object(&mut self, depth: u32) -> Result<()> {
        let csg = depth < MAX_DEPTH && self.u.ratio(1, 4)?;
        if csg {
            const OPS: [&str; 4] = ["union", "intersection", "difference", "merge"];
            let op = OPS[self.pick(4)? as usize];
            let _ = write!(self.out, "{op} {{ ");
            let n = self.pick(3)? + 1;
            for _ in 0..n {
                self.object(depth + 1)?;
                self.w(" ");
            }
        } else {
            self.shape()?;
        }
        self.modifiers(depth)?;
        self.w("}");
        Ok(())
    }

    /// A shape's keyword and parameters, with the block left open.
    fn shape(&mut self) -> Result<()> {
        if self.objects > 0 && self.u.ratio(1, 6)? {
            let n = self.pick(self.objects)?;
            let _ = write!(self.out, "object {{ O{n} ");
            return Ok(());
        }
        if self.macros > 0 && self.u.ratio(1, 8)? {
            let n = self.pick(self.macros)?;
            let _ = write!(self.out, "object {{ M{n}(");
            self.float(2)?;
            self.w(") ");
            return Ok(());
        }
        let d = 2;
        match self.pick(17)? {
            0 => {
                self.w("sphere { ");
                self.vector(d)?;
                self.w(", ");
                self.float(d)?;
            }
            1 => {
                self.w("box { ");
                self.vector(d)?;
                self.w(", ");
                self.vector(d)?;
            }
            2 => {
                self.w("plane { ");
                self.vector(d)?;
                self.w(", ");
                self.float(d)?;
            }
            3 | 4 => {
                let cone = self.u.ratio(1, 2)?;
                self.w(if cone { "cone { " } else { "cylinder { " });
                self.vector(d)?;
                self.w(", ");
                if cone {
                    self.float(d)?;
                    self.w(", ");
                }
                self.vector(d)?;
                self.w(", ");
                self.float(d)?;
                if self.u.ratio(1, 3)? {
                    self.w(" open");
                }
            }
            5 => {
                self.w("torus { ");
                self.float(d)?;
                self.w(", ");
                self.float(d)?;
                if self.u.ratio(1, 2)? {
                    self.w(" sturm");
                }
            }
            6 => {
                self.w("disc { ");
                self.vector(d)?;
                self.w(", ");
                self.vector(d)?;
                self.w(", ");
                self.float(d)?;
            }
            7 => {
                self.w("triangle { ");
                self.vector(d)?;
                self.w(", ");
                self.vector(d)?;
                self.w(", ");
                self.vector(d)?;
            }
            8 => {
                self.w("superellipsoid { <");
                self.float(d)?;
                self.w(", ");
                self.float(d)?;
                self.w(">");
            }
            9 => {
                self.w("quartic { <1,0,0,0,0,0,0,0,0,-1.5,0,0,0,0,0,0,0,0,0,0,0,0,1,0,0,0,0,0,0,0,0,-1.5,0,0,0>");
            }
            10 => {
                self.w("blob { threshold ");
                self.float(d)?;
                self.w(" sphere { ");
                self.vector(d)?;
                self.w(", 1, ");
                self.float(d)?;
                self.w(" } cylinder { -x, x, 0.5, 1 }");
            }
            11 => {
                let kind =
                    ["linear_spline", "quadratic_spline", "cubic_spline", "bezier_spline"][self.pick(4)? as usize];
                let _ = write!(
                    self.out,
                    "lathe {{ {kind} 8, <0,0>, <1,0>, <1,1>, <0.5,2>, <0.2,2.5>, <1,3>, <0,3.5>, <0,4>"
                );
            }
            12 => {
                self.w("prism { linear_sweep linear_spline 0, 1, 4, <0,0>, <1,0>, <0,1>, <0,0>");
            }
            13 => {
                let r = self.pick(20)? + 1;
                let _ = write!(self.out, "isosurface {{ function {{ x*x + y*y + z*z - {r} * 0.1");
                self.w(" } contained_by { box { -2, 2 } } max_gradient 4");
            }
            14 => {
                self.w("text { ttf \"timrom.ttf\" \"Ab\" ");
                self.float(d)?;
                self.w(", 0");
            }
            15 => {
                self.w("ovus { abs(");
                self.float(d)?;
                self.w("), abs(");
                self.float(d)?;
                self.w(")");
            }
            _ => {
                self.w("sphere_sweep { linear_spline 3, <0,0,0>, 0.5, <1,1,0>, 0.3, <2,0,1>, ");
                self.float(d)?;
            }
        }
        self.w(" ");
        Ok(())
    }

    fn modifiers(&mut self, depth: u32) -> Result<()> {
        let n = self.pick(4)?;
        for _ in 0..n {
            match self.pick(9)? {
                0 => {
                    self.w("translate ");
                    self.vector(2)?;
                }
                1 => {
                    self.w("rotate ");
                    self.vector(2)?;
                }
                2 => {
                    self.w("scale ");
                    self.vector(2)?;
                }
                3 | 4 => self.texture()?,
                5 => self.w("inverse"),
                6 => {
                    self.w("interior { ior ");
                    self.float(2)?;
                    self.w(" }");
                }
                7 if depth < MAX_DEPTH => {
                    // Clipping objects may not have textures.
                    self.w("clipped_by { sphere { ");
                    self.vector(2)?;
                    self.w(", ");
                    self.float(2)?;
                    self.w(" } }");
                }
                _ => self.w("no_shadow"),
            }
            self.w(" ");
        }
        Ok(())
    }

    fn texture(&mut self) -> Result<()> {
        const PATTERNS: [&str; 10] = [
            "onion",
            "gradient x",
            "bozo",
            "marble",
            "wood",
            "granite",
            "agate",
            "leopard",
            "crackle",
            "spiral1 3",
        ];
        self.w("texture { pigment { ");
        match self.pick(3)? {
            0 => {
                self.w("rgbft ");
                self.vector(2)?;
            }
            _ => {
                let p = PATTERNS[self.pick(PATTERNS.len() as u32)? as usize];
                let _ = write!(self.out, "{p} color_map {{ [0 rgb 1] [1 rgbt <1, 0, 0, 0.5>] }}");
                if self.u.ratio(1, 3)? {
                    self.w(" turbulence 0.5");
                }
            }
        }
        self.w(" } ");
        if self.u.ratio(1, 2)? {
            const NORMALS: [&str; 4] = ["bumps 0.5", "ripples 1", "dents 0.3", "wrinkles 0.5"];
            let n = NORMALS[self.pick(4)? as usize];
            let _ = write!(self.out, "normal {{ {n} }} ");
        }
        if self.u.ratio(1, 2)? {
            self.w("finish { phong 1 reflection ");
            self.float(2)?;
            self.w(" }");
        }
        self.w(" }");
        Ok(())
    }
}
