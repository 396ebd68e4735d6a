use faer::Mat;
use sailtrim_physics::Vec3;
use sailtrim_physics::geometry::mesh::Lattice;
use sailtrim_physics::geometry::{Camber, Geometry, GeometryLimits, Reference, Section, Spacing, Surface};
use sailtrim_physics::vlm::kernel::horseshoe;

#[test]
fn pivots() {
    let sec = |y: f64| Section { leading_edge_m: Vec3::new(0.0, y, 0.0), chord_m: 1.0, twist_rad: 0.0, camber: Camber::FlatPlate, controls: vec![] };
    let s = Surface { name: "w".into(), sections: vec![sec(-3.0), sec(3.0)], chordwise_panels: 4, chordwise_spacing: Spacing::Cosine, spanwise_panels: 10, spanwise_spacing: Spacing::Cosine, mirror_y_m: None, profile_polar: None };
    let g = Geometry { surfaces: vec![s.clone(), s], reference: Reference { area_m2: 6.0, chord_m: 1.0, span_m: 6.0, point_m: Vec3::ZERO } };
    let l = Lattice::new(&g, &GeometryLimits::default()).unwrap();
    let n = l.panels.len();
    let a = Mat::<f64>::from_fn(n, n, |i, j| horseshoe(l.panels[i].control_point, l.panels[j].bound_a, l.panels[j].bound_b, 1.0).dot(l.panels[i].normal));
    let lu = a.partial_piv_lu();
    let d: Vec<f64> = lu.U().diagonal().column_vector().iter().map(|x| x.abs()).collect();
    let hi = d.iter().cloned().fold(0.0, f64::max);
    let lo = d.iter().cloned().fold(f64::INFINITY, f64::min);
    println!("n {n} lo {lo:e} hi {hi:e} ratio {:e}", lo / hi);
    let mut ds = d.clone(); ds.sort_by(|a,b| a.partial_cmp(b).unwrap()); println!("{:?}", &ds[..45]);
}
