//! Study output: a CSV time series and particle frames as VTK PolyData (.vtp) with a ParaView
//! collection (.pvd), or as plain CSV.

use crate::mps::Solver;
use crate::mps::particles::Kind;
use crate::tank::placement::{Kinematics, VecD};
use std::fmt::Write as _;
use std::io::Write;
use std::path::Path;

/// Header of the time-series CSV for `n_sensors` sensors, `n_gauges` gauges and
/// `n_internals` internals.
pub fn timeseries_header(n_sensors: usize, n_gauges: usize, n_internals: usize) -> String {
    let mut h = String::from("time");
    for k in 1..=n_sensors {
        let _ = write!(h, ",sensor[{k}].p,sensor[{k}].p_max,sensor[{k}].p_mean");
    }
    h += ",force.x,force.z,moment.y";
    for k in 1..=n_internals {
        let _ = write!(
            h,
            ",internal[{k}].force_x,internal[{k}].force_z,internal[{k}].moment_y"
        );
    }
    for k in 1..=n_gauges {
        let _ = write!(h, ",gauge[{k}].elevation");
    }
    h += ",solver.fluid_particles,solver.substeps,solver.ppe_iterations,solver.max_courant";
    h
}

/// One time-series row after an advance.
pub fn timeseries_row(s: &Solver) -> String {
    let m = s.measure();
    let r = s.last_report();
    let mut row = format!("{}", m.time);
    for k in 0..m.sensor_pressure.len() {
        let _ = write!(
            row,
            ",{},{},{}",
            m.sensor_pressure[k], r.sensor_max[k], r.sensor_mean[k]
        );
    }
    let _ = write!(row, ",{},{},{}", m.force.x, m.force.y, m.moment);
    for [fx, fz, my] in &r.internal_loads {
        let _ = write!(row, ",{fx},{fz},{my}");
    }
    for g in &m.gauge_elevation {
        let _ = write!(row, ",{g}");
    }
    let _ = write!(
        row,
        ",{},{},{},{}",
        m.fluid_inside, r.substeps, r.ppe_iterations, r.max_courant
    );
    row
}

/// Writes fluid and wall particles (tank frame) as a .vtp file: pressure, the velocity relative to
/// the tank as a vector (for glyphs and stream tracers) and its magnitude, the kind (0 fluid,
/// 1 wall) and the particle id (stable over a run: for tracks). A 2D section lies in
/// ParaView's x-y plane (its z along y); a 3D tank keeps its axes.
pub fn write_vtp<const D: usize, K: Kinematics<D>>(
    path: &Path,
    s: &Solver<D, K>,
) -> std::io::Result<()> {
    let p = s.particles();
    let n = p.n_active();
    let kin = s.kinematics();
    let pivot = s.pivot();
    // Three components: a 2D point padded with 0.
    let xyz = |v: VecD<D>| (v[0], v[1], if D == 3 { v[2] } else { 0.0 });
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(f, r#"<?xml version="1.0"?>"#)?;
    writeln!(
        f,
        r#"<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian">"#
    )?;
    writeln!(
        f,
        r#"<PolyData><Piece NumberOfPoints="{n}" NumberOfVerts="{n}">"#
    )?;
    writeln!(
        f,
        r#"<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">"#
    )?;
    for i in 0..n {
        let (x, y, z) = xyz(kin.to_tank(p.position[i], pivot));
        writeln!(f, "{x} {y} {z}")?;
    }
    writeln!(f, "</DataArray></Points>")?;
    writeln!(
        f,
        r#"<PointData Scalars="pressure" Vectors="velocity"><DataArray type="Float64" Name="pressure" format="ascii">"#
    )?;
    for i in 0..n {
        writeln!(f, "{}", p.pressure[i])?;
    }
    // Velocity relative to the tank, in the tank frame (what the eye sees in the tank).
    let relative: Vec<_> = (0..n)
        .map(|i| {
            let wall = kin.velocity_of(kin.to_tank(p.position[i], pivot), pivot);
            kin.rotate_to_tank(p.velocity[i] - wall)
        })
        .collect();
    writeln!(
        f,
        r#"</DataArray><DataArray type="Float64" Name="velocity" NumberOfComponents="3" format="ascii">"#
    )?;
    for v in &relative {
        let (x, y, z) = xyz(*v);
        writeln!(f, "{x} {y} {z}")?;
    }
    writeln!(
        f,
        r#"</DataArray><DataArray type="Float64" Name="speed" format="ascii">"#
    )?;
    for v in &relative {
        writeln!(f, "{}", v.norm())?;
    }
    writeln!(
        f,
        r#"</DataArray><DataArray type="Int32" Name="id" format="ascii">"#
    )?;
    for i in 0..n {
        writeln!(f, "{}", p.id[i])?;
    }
    writeln!(
        f,
        r#"</DataArray><DataArray type="Int32" Name="kind" format="ascii">"#
    )?;
    for i in 0..n {
        writeln!(f, "{}", p.kind(i) as i32)?;
    }
    writeln!(f, "</DataArray></PointData>")?;
    writeln!(
        f,
        r#"<Verts><DataArray type="Int32" Name="connectivity" format="ascii">"#
    )?;
    for i in 0..n {
        writeln!(f, "{i}")?;
    }
    writeln!(
        f,
        r#"</DataArray><DataArray type="Int32" Name="offsets" format="ascii">"#
    )?;
    for i in 0..n {
        writeln!(f, "{}", i + 1)?;
    }
    writeln!(f, "</DataArray></Verts></Piece></PolyData></VTKFile>")?;
    Ok(())
}

/// Writes the same particles as CSV: x, z (tank frame), pressure, kind (0 fluid, 1 wall).
pub fn write_particle_csv(path: &Path, s: &Solver) -> std::io::Result<()> {
    let p = s.particles();
    let kin = s.kinematics();
    let pivot = s.scene().pivot;
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(f, "x,z,pressure,kind")?;
    for i in 0..p.n_active() {
        let q = kin.to_tank(p.position[i], pivot);
        let kind = if p.kind(i) == Kind::Fluid { 0 } else { 1 };
        writeln!(f, "{},{},{},{kind}", q.x, q.y, p.pressure[i])?;
    }
    Ok(())
}

/// The ParaView collection that strings the frames into a time series.
pub fn write_pvd(path: &Path, frames: &[(f64, String)]) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(f, r#"<?xml version="1.0"?>"#)?;
    writeln!(
        f,
        r#"<VTKFile type="Collection" version="0.1"><Collection>"#
    )?;
    for (t, file) in frames {
        writeln!(f, r#"<DataSet timestep="{t}" file="{file}"/>"#)?;
    }
    writeln!(f, "</Collection></VTKFile>")?;
    Ok(())
}
