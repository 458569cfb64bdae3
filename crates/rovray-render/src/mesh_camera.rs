//! Rays of a `mesh_camera`: each pixel maps to a mesh face (by index or by
//! the faces' uv coordinates); the ray starts on the face and leaves along
//! its normal, as POV-Ray 3.7 shoots them.

use crate::ray::Ray;
use crate::trace::TraceColour;
use glam::DVec3;
use rovray_scene::{Camera, MeshCamera, MeshData, MeshTriangle, Rgb};

/// Origin and (unnormalised) direction of ray `number` for the sample at
/// `(x, y)` (pixel column and row, centre at +0.5), or None where the
/// pixel has no face.
pub fn face_ray(
    mc: &MeshCamera,
    camera: &Camera,
    x: f64,
    y: f64,
    size: (f64, f64),
    number: usize,
) -> Option<(DVec3, DVec3)> {
    let (w, h) = size;
    // Positions are clamped to the image, then truncated to face indices.
    let x = (x + 0.5).clamp(0.0, w - 1.0);
    let y = (y - 0.5).clamp(0.0, h - 1.0);
    let row_major = y as u32 as usize * w as u32 as usize + x as u32 as usize;
    let (transform, origin, dir) = match mc.distribution {
        0 => {
            let (mesh, t) = mc.meshes.get(number)?;
            let (o, d) = centroid_ray(mesh, mesh.triangles.get(row_major)?);
            (t, o, d)
        }
        1 => {
            // Ray `number` would read face `index + number · total`, beyond
            // the faces for every ray but the first.
            let total: usize = mc.meshes.iter().map(|(m, _)| m.triangles.len()).sum();
            let mut index = row_major + number * total;
            let mut found = None;
            for (mesh, t) in &mc.meshes {
                if index < mesh.triangles.len() {
                    found = Some((t, centroid_ray(mesh, &mesh.triangles[index])));
                    break;
                }
                index -= mesh.triangles.len();
            }
            let (t, (o, d)) = found?;
            (t, o, d)
        }
        2 => {
            let n = mc.meshes.len();
            let (mesh, t) = mc.meshes.get((x / (w / n as f64)) as u32 as usize)?;
            let index = y as u32 as usize * (w as u32 as usize / n) + x as u32 as usize;
            let (o, d) = centroid_ray(mesh, mesh.triangles.get(index)?);
            (t, o, d)
        }
        _ => {
            let (mesh, t) = mc.meshes.first()?;
            let u = (x - 0.5) / w;
            let v = 1.0 - (y + 0.5) / h;
            let (o, d) = mesh
                .triangles
                .iter()
                .enumerate()
                .find_map(|(i, tri)| uv_ray(mesh, i, tri, u, v))?;
            (t, o, d)
        }
    };
    // The camera's location z moves the origin along the ray; a negative
    // direction z reverses it.
    let mut origin = origin + dir * camera.location.z;
    let mut dir = if camera.direction.z < -1e-10 { -dir } else { dir };
    if let Some(t) = transform {
        origin = t.point(origin);
        dir = t.normal(dir);
    }
    Some((origin, dir))
}

/// The face's centroid (summed in single precision, as the vertices are
/// stored) and its normal.
fn centroid_ray(mesh: &MeshData, tri: &MeshTriangle) -> (DVec3, DVec3) {
    let [a, b, c] = tri.p.map(|i| mesh.vertices[i as usize]);
    let centre = (a + b + c) / 3.0;
    (centre.as_dvec3(), mesh.normals[tri.normal as usize].as_dvec3())
}

/// The point of the face whose uv coordinates are `(u, v)`, if inside it.
fn uv_ray(mesh: &MeshData, index: usize, tri: &MeshTriangle, u: f64, v: f64) -> Option<(DVec3, DVec3)> {
    let [p1, p2, p3] = mesh
        .uv_indices(index)
        .map(|i| mesh.uvs.get(i as usize).copied().unwrap_or([0.0, 0.0]));
    let scale = (p2[0] - p1[0]) * (p3[1] - p1[1]) - (p3[0] - p1[0]) * (p2[1] - p1[1]);
    let b1 = ((p2[0] - u) * (p3[1] - v) - (p3[0] - u) * (p2[1] - v)) / scale;
    let b2 = ((p3[0] - u) * (p1[1] - v) - (p1[0] - u) * (p3[1] - v)) / scale;
    let b3 = ((p1[0] - u) * (p2[1] - v) - (p2[0] - u) * (p1[1] - v)) / scale;
    if b1 < 0.0 || b2 < 0.0 || b3 < 0.0 {
        return None;
    }
    let [a, b, c] = tri.p.map(|i| mesh.vertices[i as usize].as_dvec3());
    Some((a * b1 + b * b2 + c * b3, mesh.normals[tri.normal as usize].as_dvec3()))
}

/// One sample of a mesh camera: the average of the rays that have a face
/// (`ray_for(n)` for each of the camera's rays per pixel), transparent
/// black when none has.
pub fn sample(
    mc: &MeshCamera,
    mut ray_for: impl FnMut(usize) -> Option<Ray>,
    mut trace: impl FnMut(&Ray) -> TraceColour,
) -> TraceColour {
    let mut sum = TraceColour {
        rgb: Rgb::BLACK,
        t: 0.0,
    };
    let mut traced = 0usize;
    for n in 0..mc.rays_per_pixel {
        if let Some(ray) = ray_for(n) {
            let c = trace(&ray);
            sum.rgb += c.rgb;
            sum.t += c.t;
            traced += 1;
        }
    }
    if traced == 0 {
        return TraceColour {
            rgb: Rgb::BLACK,
            t: 1.0,
        };
    }
    let n = traced as f32;
    TraceColour {
        rgb: sum.rgb * (1.0 / n),
        t: sum.t / n,
    }
}
