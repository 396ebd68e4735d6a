//! A geometry in other length units: every length times one factor (an AVL
//! file written in inches or feet, whose `.mass` file names its length
//! unit, becomes metres). Coefficients, angles, camber and directions are
//! unitless and stay.

use super::{Body, Geometry, Reference};

impl Geometry {
    /// The same geometry with every length multiplied by `factor` (areas by
    /// its square): e.g. 0.0254 for a file in inches.
    pub fn scaled(&self, factor: f64) -> Geometry {
        let mut g = self.clone();
        for surface in &mut g.surfaces {
            surface.mirror_y_m = surface.mirror_y_m.map(|y| y * factor);
            for section in &mut surface.sections {
                section.leading_edge_m *= factor;
                section.chord_m *= factor;
            }
        }
        for body in &mut g.bodies {
            let Body {
                nodes_m, radii_m, ..
            } = body;
            nodes_m.iter_mut().for_each(|p| *p *= factor);
            radii_m.iter_mut().for_each(|r| *r *= factor);
        }
        let r = self.reference;
        g.reference = Reference {
            area_m2: r.area_m2 * factor * factor,
            chord_m: r.chord_m * factor,
            span_m: r.span_m * factor,
            point_m: r.point_m * factor,
            cd_parasite: r.cd_parasite,
        };
        g
    }
}
