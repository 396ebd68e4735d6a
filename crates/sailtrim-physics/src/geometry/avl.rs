//! Import of AVL 3.x geometry files (`.avl`, Drela & Youngren's Athena Vortex
//! Lattice) into a [`Geometry`], as AVL 3.52 reads them.
//!
//! [`parse_avl_with`] reads the text of a file (it never opens one; airfoil
//! files come from the caller) and follows AVL's `INPUT` (ainput.f) and the
//! user primer `avl_doc.txt`, section *Geometry Input File*. Every line is
//! understood (with a [`Warning`] where sailtrim approximates), or an [`AvlError`]
//! naming it (1-based line numbers of the original text). Anything accepted
//! but approximated, or where sailtrim's answer may differ from AVL's, is a
//! [`Warning`] in [`AvlFile::warnings`]: the one place the edge reads them.
//!
//! # Lines
//!
//! Blank lines are ignored, as are comment lines, whose first non-blank
//! character is `#` or `!`; everything from a `!` to the end of a line is
//! ignored too (AVL's `RDLINE`). A `#` later in a line is *not* a comment, as in
//! AVL, so names may contain it. Numbers are separated by blanks or commas and
//! may use a Fortran `D` exponent. A data line is read for its leading numbers;
//! whatever follows them (more numbers, or free text such as the `| Mach`
//! annotations of AVL's samples) is ignored, as AVL's list-directed reads and
//! `GETFLT` ignore it.
//!
//! # Header
//!
//! The first five significant lines: title; `Mach`; `iYsym iZsym Zsym`;
//! `Sref Cref Bref`; `Xref Yref Zref`; then an optional `CDp` line (a line
//! starting with a number), returned as [`AvlFile::cd_parasite`] and
//! [`Reference::cd_parasite`] (0 when absent, as in AVL): the VLM adds it to
//! CD along the freestream, with no moment (aero.f `AERO`).
//!
//! * `iYsym = 0` — no symmetry. `iYsym = 1` is imported as geometry: every
//!   surface is mirrored about y = 0 (`mirror_y_m = Some(0.0)`), with a
//!   [`Warning`]: in symmetric flight this is the same flow; in sideslip, roll
//!   or yaw sailtrim solves the real full configuration where AVL would
//!   impose symmetry. YDUPLICATE with iYsym = 1 is an error (AVL refuses
//!   `YDUPLICATE 0.0`; another plane is not supported either). `iYsym = −1`
//!   and `iZsym ≠ 0` (ground effect / free surface) cannot be represented
//!   and are errors. As in AVL only the sign of iYsym and iZsym counts.
//! * `Sref`, `Cref`, `Bref` must be positive (AVL silently replaces a
//!   non-positive value by 1; this importer reports it). `0 ≤ Mach < 1`,
//!   `CDp ≥ 0`.
//! * Lengths are taken as metres: AVL's `Lunit` lives in the `.mass` file,
//!   which is not read.
//!
//! # Keywords
//!
//! As in AVL only the first four characters of a keyword count, in any case,
//! and the rest of a keyword line is ignored except for the `X1 X2` chord
//! range of NACA, AIRFOIL and AFILE. Each keyword takes its data from the next
//! significant line (NOALBE and NOLOAD have none).
//!
//! | keyword | data | becomes |
//! |---|---|---|
//! | `SURFACE` | name; `Nchord Cspace [Nspan Sspace]` | a [`Surface`] |
//! | `COMPONENT` / `INDEX` | `Lcomp` | [`SurfaceOptions::component`]; without it a surface is its own component, numbered as AVL numbers surfaces (images counted), so it can share a number with an explicit `Lcomp` as in AVL |
//! | `YDUPLICATE` | `Ydupl` | `mirror_y_m = Some(Ydupl)` (not scaled or translated, as in AVL) |
//! | `SCALE` | `Xscale Yscale Zscale` | applied to every section's leading edge (chord × Xscale), before TRANSLATE |
//! | `TRANSLATE` | `dX dY dZ` | added to every leading edge |
//! | `ANGLE` | `dAinc` (degrees) | added to every section's incidence |
//! | `NOWAKE` | — | [`SurfaceOptions::sheds_wake`] = false |
//! | `NOALBE` | — | [`SurfaceOptions::sees_freestream`] = false |
//! | `NOLOAD` | — | [`SurfaceOptions::counts_loads`] = false |
//! | `SECTION` | `Xle Yle Zle Chord Ainc [Nspan Sspace]` | a [`Section`]; Ainc degrees → `twist_rad` |
//! | `NACA [X1 X2]` | `dddd` | AVL's tabulated mean line (50 slopes, Akima spline) as a [`Camber::Table`] |
//! | `AIRFOIL [X1 X2]` | `x y` lines | the mean line of the coordinates ([`super::airfoil`]) |
//! | `AFILE [X1 X2]` | file name (quotes allowed) | the mean line of the file the caller gives; none is [`AvlError::MissingAirfoil`] |
//! | `CDCL` | `CL1 CD1 CL2 CD2 CL3 CD3` | [`SectionOptions::cd_cl_polar`] of the last SECTION, or of every later one before the first; the VLM adds the strip drag as AVL's `SFFORC` does |
//! | `CLAF` | `CLaf` | [`SectionOptions::lift_slope_factor`]; outside 0 … 2 it is 1, with a warning, as AVL does |
//! | `CONTROL` | `name [gain Xhinge XYZhvec SgnDup]` | a [`SectionControl`] on the last SECTION (AVL's defaults 1, 0, 0 0 0, 1) |
//! | `DESIGN` | `name [weight]` | nothing, with a warning: AVL's design variables are 0 unless set |
//! | `BODY` (with `TRANSLATE`, `SCALE`, `YDUPLICATE`, `BFILE`, `BSEC`) | name; `Nbody Bspace` | a [`Body`] laid as AVL 3.52's `MAKEBODY` lays it from the BFILE (the caller gives its text, as for AFILE), with a warning; `BSEC` is read and unused, as in AVL |
//!
//! SCALE, TRANSLATE and ANGLE act on the whole surface wherever they appear in
//! it; if one appears twice the last one counts (avl_doc). A non-zero hinge
//! vector is scaled component-wise by SCALE, as AVL's `MAKESURF` does;
//! `0 0 0` becomes `hinge_axis: None` (along the hinge line). `gain` is copied
//! unchanged: AVL's unit is degrees of deflection per unit of control
//! variable, a pure ratio when the control variable is itself an angle. A
//! negative Xhinge is AVL's leading-edge control over `0 … −Xhinge` of the
//! chord. SgnDup is taken per interval from its first section (amake.f).
//!
//! Anything unknown is refused ([`AvlError::UnsupportedKeyword`]; AVL skips
//! unknown lines with a message).
//! Keywords out of place (a SECTION before any SURFACE, a NACA or CONTROL
//! before the surface's first SECTION) are [`AvlError::Invalid`].
//!
//! # Panelling
//!
//! `Nchord` → `chordwise_panels`. If the SURFACE line gives `Nspan` (and it is
//! not 0, which AVL treats as absent), the surface gets
//! [`SpanwiseLayout::WholeSurface`]: the spacing laid once across the whole
//! surface, the nodes nearest interior sections moved onto them (amake.f).
//! AVL measures that arc on the sections as written, before `SCALE`, so a
//! surface with unequal `Yscale` and `Zscale` (b737.avl's wing: `1 1 0.07`)
//! carries the unscaled arc (`section_arc`) and shares its strips as AVL does.
//! Otherwise each SECTION but the last gives the strips to the next one
//! ([`SpanwiseLayout::PerSegment`]; a section without them gives a gap, as
//! in AVL); the last section's are ignored, as in AVL.
//!
//! Spacing parameters map onto [`Spacing`] (avl_doc, *Vortex Lattice Spacing
//! Distributions*; sgutil.f `SPACER` and `CSPACER`): `0` and `±3` equal →
//! `Uniform`, `±1` cosine → `Cosine`; spanwise `2` (sine, bunched at the
//! start) → `NegativeSine` and `−2` → `Sine`; chordwise `±2` and every blend
//! (e.g. `0.5`, `−1.5`) → [`Spacing::Avl`], which lays AVL's exact
//! distribution. Values outside −3 … +3 are refused.
//!
//! # Validation
//!
//! The result passes [`Geometry::validate`] with the default
//! [`GeometryLimits`]; a [`GeometryError`] is returned as
//! [`AvlError::Geometry`] with the line the offending value came from: the
//! SECTION's data line for a leading edge, chord or incidence (the SCALE line
//! when scaling made a positive chord non-positive), the NACA/AFILE line for a
//! camber, the CONTROL's data line for a control, the SURFACE's `Nchord` line
//! for panel counts, and the SURFACE keyword line for a surface with fewer
//! than two sections. A mirrored surface that crosses or lies in its mirror
//! plane (which would overlap its own image) is refused as well. Surfaces
//! lying on each other are refused when the lattice is built
//! ([`GeometryError::Overlap`]).

use std::sync::Arc;

use super::airfoil::{Airfoil, AirfoilError, AirfoilFormat, ContourLine};
use super::camber::{SlopeTable, akima};
use super::{
    Body, Camber, CdClPolar, Geometry, GeometryError, GeometryLimits, MAX_BODY_NODES, Reference,
    Section, SectionControl, SectionOptions, SegmentStrips, Spacing, SpanwiseLayout, Surface,
    SurfaceOptions,
};
use crate::vector::Vec3;

/// Something accepted from the file that sailtrim approximates or leaves
/// out, or where its answer may differ from AVL's: the edge reports these
/// beside the results (the `warnings` of [`AvlFile`] are the one place).
#[derive(Debug, Clone, PartialEq)]
pub struct Warning {
    /// 1-based line of the keyword (or data line) concerned.
    pub line: usize,
    /// The AVL keyword (`BODY`, `DESIGN`, `AFILE`, …) or header item (`iYsym`).
    pub keyword: String,
    /// What is approximated or left out, and its effect.
    pub message: String,
}

/// A parsed AVL geometry file.
#[derive(Debug, Clone, PartialEq)]
pub struct AvlFile {
    /// The case title (first line).
    pub title: String,
    /// Default freestream Mach number of the header.
    pub mach: f64,
    /// The lifting surfaces and reference quantities, validated.
    pub geometry: Geometry,
    /// Header `CDp`: parasite drag coefficient, 0 if the line is absent; also
    /// in `geometry.reference.cd_parasite`, where the VLM adds it to CD.
    pub cd_parasite: f64,
    /// What was accepted but approximated or left out, in line order.
    pub warnings: Vec<Warning>,
}

/// Why an AVL file was refused. Line numbers are 1-based lines of the text
/// given to [`parse_avl`], comment and blank lines included.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AvlError {
    /// A keyword sailtrim does not import (NOWAKE, CDCL, …) or does not know.
    #[error("line {line}: keyword {keyword} is not supported: {reason}")]
    UnsupportedKeyword {
        line: usize,
        keyword: String,
        reason: String,
    },
    /// An `AFILE` (or a body's `BFILE`) whose file text the caller did not provide.
    #[error("line {line}: {keyword} \"{file}\": no text was given for this file")]
    MissingAirfoil {
        line: usize,
        keyword: String,
        file: String,
    },
    /// An airfoil (an `AFILE`'s file, or `AIRFOIL` coordinates) that could not be used.
    #[error("line {line}: {keyword} \"{file}\": {source}")]
    Airfoil {
        line: usize,
        keyword: String,
        file: String,
        source: AirfoilError,
    },
    /// A line that does not hold what its place in the file calls for.
    #[error("line {line}: expected {what}, found \"{found}\"")]
    Expected {
        line: usize,
        what: String,
        found: String,
    },
    /// The text ended where more data was required.
    #[error("the file ended where {what} was expected")]
    UnexpectedEnd { what: String },
    /// A well-formed line whose content sailtrim cannot accept.
    #[error("line {line}: {reason}")]
    Invalid { line: usize, reason: String },
    /// The imported geometry failed [`Geometry::validate`]; `line` is where the
    /// offending value came from.
    #[error("line {line}: {source}")]
    Geometry { line: usize, source: GeometryError },
}

impl AvlError {
    /// The line the error refers to; `None` when the file ended early.
    pub fn line(&self) -> Option<usize> {
        match self {
            AvlError::UnsupportedKeyword { line, .. }
            | AvlError::MissingAirfoil { line, .. }
            | AvlError::Airfoil { line, .. }
            | AvlError::Expected { line, .. }
            | AvlError::Invalid { line, .. }
            | AvlError::Geometry { line, .. } => Some(*line),
            AvlError::UnexpectedEnd { .. } => None,
        }
    }
}

/// Parses the text of an AVL geometry file that needs no airfoil files (an
/// `AFILE` is then a [`AvlError::MissingAirfoil`]). See the [module documentation](self).
pub fn parse_avl(text: &str) -> Result<AvlFile, AvlError> {
    parse_avl_with(text, &|_| None)
}

/// Parses the text of an AVL geometry file; `airfoils` gives the text of the
/// airfoil file an `AFILE` (or body file a `BFILE`) names (the name exactly as written in the file,
/// quotes removed), or `None` when there is none. The crate reads no files:
/// the caller resolves names (AVL resolves them relative to its working
/// directory; a CLI would use the `.avl` file's folder).
pub fn parse_avl_with(
    text: &str,
    airfoils: &dyn Fn(&str) -> Option<String>,
) -> Result<AvlFile, AvlError> {
    parse_avl_within(text, airfoils, &GeometryLimits::default())
}

/// As [`parse_avl_with`], validating the geometry against the caller's
/// `limits` (a service's panel limit is then reported at the line that
/// passes it, with the service's number, before anything is meshed).
pub fn parse_avl_within(
    text: &str,
    airfoils: &dyn Fn(&str) -> Option<String>,
    limits: &GeometryLimits,
) -> Result<AvlFile, AvlError> {
    let mut reader = Reader::new(text);
    let mut warnings: Vec<Warning> = Vec::new();

    let title = reader
        .require(|| "the title line".to_string())?
        .text
        .to_string();

    let mach_line = reader.require(|| "the Mach line".to_string())?;
    let mach = numbers(mach_line, 1, 1, "1 number: Mach")?[0];
    if !(0.0..1.0).contains(&mach) {
        return Err(invalid(
            mach_line,
            format!("Mach must be within [0, 1) for the Prandtl-Glauert correction, got {mach}"),
        ));
    }

    let sym_line = reader.require(|| "the iYsym iZsym Zsym line".to_string())?;
    let sym = numbers(sym_line, 3, 3, "3 numbers: iYsym iZsym Zsym")?;
    let iysym = flag(sym[0], "iYsym", sym_line)?;
    let izsym = flag(sym[1], "iZsym", sym_line)?;
    if iysym < 0 {
        return Err(invalid(
            sym_line,
            "iYsym = -1 (antisymmetric about Y = 0, X-Z plane at constant Cp) is not supported; \
             use 0, or 1 to mirror every surface about y = 0"
                .to_string(),
        ));
    }
    if izsym != 0 {
        return Err(invalid(
            sym_line,
            format!(
                "iZsym = {} (Z symmetry about Z = Zsym: ground effect or free surface) is not supported; use 0",
                sym[1]
            ),
        ));
    }

    let ref_line = reader.require(|| "the Sref Cref Bref line".to_string())?;
    let r = numbers(ref_line, 3, 3, "3 numbers: Sref Cref Bref")?;
    for (name, value) in [("Sref", r[0]), ("Cref", r[1]), ("Bref", r[2])] {
        if value <= 0.0 {
            return Err(invalid(
                ref_line,
                format!("{name} must be positive, got {value}"),
            ));
        }
    }

    let point_line = reader.require(|| "the Xref Yref Zref line".to_string())?;
    let p = numbers(point_line, 3, 3, "3 numbers: Xref Yref Zref")?;

    let mut cd_parasite = 0.0;
    if let Some(line) = reader.peek()
        && starts_with_number(line)
    {
        reader.next();
        cd_parasite = numbers(line, 1, 1, "1 number: CDp")?[0];
        if cd_parasite < 0.0 {
            return Err(invalid(
                line,
                format!("CDp must not be negative, got {cd_parasite}"),
            ));
        }
    }

    let header = Header {
        mirror_about_y0: iysym > 0,
        sym_line: sym_line.number,
        ref_line: ref_line.number,
        point_line: point_line.number,
    };
    if iysym > 0 {
        warnings.push(Warning {
            line: sym_line.number,
            keyword: "iYsym".into(),
            message: "iYsym = 1: every surface is mirrored about y = 0 and the mirror image is solved \
                      as real geometry; in symmetric flight this is AVL's answer, but in sideslip, roll \
                      or yaw, or with antisymmetric controls, AVL imposes symmetry and reports CY = Cl = \
                      Cn = 0 where sailtrim gives the full configuration's"
                .into(),
        });
    }

    let mut built: Vec<(Surface, SurfaceLines)> = Vec::new();
    let mut current: Option<SurfaceDraft> = None;
    // The BODY being read; AVL builds it at the next SURFACE, BODY or the
    // end of the file (ainput.f), after whatever keywords it holds.
    let mut body: Option<BodyDraft> = None;
    let mut bodies: Vec<Body> = Vec::new();
    let mut body_lines: Vec<usize> = Vec::new();
    // AVL numbers surfaces in order, a YDUPLICATE image counting as one
    // more; a surface without COMPONENT is its own component, that number.
    let mut avl_surface_count = 0usize;
    let mut pending: Option<Line<'_>> = None;
    loop {
        let line = match pending.take() {
            Some(l) => l,
            None => match reader.next() {
                Some(l) => l,
                None => break,
            },
        };
        let word = line.text.split_whitespace().next().unwrap_or("");
        let key: String = if word.chars().count() >= 4 {
            word.chars().take(4).collect::<String>().to_uppercase()
        } else {
            String::new()
        };
        if let Some(draft) = body.as_mut() {
            if draft.read(key.as_str(), line, &mut reader, airfoils, &mut warnings)? {
                continue;
            }
            if let Some(done) = body.take() {
                for b in done.finish(&header, &mut warnings)? {
                    body_lines.push(done.keyword_line);
                    bodies.push(b);
                }
            }
        }
        match key.as_str() {
            "SURF" => {
                if let Some(draft) = current.take() {
                    avl_surface_count += 1 + usize::from(draft.ydup.is_some());
                    built.push(draft.finish(&header, &mut warnings)?);
                }
                let mut draft = SurfaceDraft::read(line, &mut reader)?;
                draft.avl_index = avl_surface_count + 1;
                current = Some(draft);
            }
            "BODY" => {
                if let Some(draft) = current.take() {
                    avl_surface_count += 1 + usize::from(draft.ydup.is_some());
                    built.push(draft.finish(&header, &mut warnings)?);
                }
                let name = reader.data(line, "BODY", "the body name")?;
                let data = reader.data(line, "BODY", "Nbody Bspace")?;
                let v = numbers(data, 2, 2, "2 numbers: Nbody Bspace")?;
                let nodes = flag(v[0], "Nbody", data)?;
                if !(-3.0..=3.0).contains(&v[1]) {
                    return Err(invalid(
                        data,
                        format!("Bspace must be within -3 ... 3, got {}", v[1]),
                    ));
                }
                body = Some(BodyDraft {
                    keyword_line: line.number,
                    data_line: data.number,
                    name: name.text.to_string(),
                    nodes,
                    spacing: v[1],
                    scale: (Vec3::repeat(1.0), data.number),
                    translate: Vec3::zeros(),
                    ydup: None,
                    shape: None,
                });
            }
            "COMP" | "INDE" => {
                let draft = in_surface(&mut current, line, "COMPONENT")?;
                let data = reader.data(line, "COMPONENT", "Lcomp")?;
                let v = numbers(data, 1, 1, "1 number: Lcomp")?;
                let c = flag(v[0], "Lcomp", data)?;
                draft.component = Some(c);
            }
            "NOWA" => {
                in_surface(&mut current, line, "NOWAKE")?.options.sheds_wake = false;
            }
            "NOAL" => {
                in_surface(&mut current, line, "NOALBE")?
                    .options
                    .sees_freestream = false;
            }
            "NOLO" => {
                in_surface(&mut current, line, "NOLOAD")?
                    .options
                    .counts_loads = false;
            }
            "CDCL" => {
                let draft = in_surface(&mut current, line, "CDCL")?;
                let data = reader.data(line, "CDCL", "CL1 CD1 CL2 CD2 CL3 CD3")?;
                let v = numbers(data, 6, 6, "6 numbers: CL1 CD1 CL2 CD2 CL3 CD3")?;
                // ainput.f: the three points sorted by CL (negative stall,
                // minimum drag, positive stall).
                let mut points = [[v[0], v[1]], [v[2], v[3]], [v[4], v[5]]];
                points.sort_by(|a, b| a[0].total_cmp(&b[0]));
                if !(points[0][0] < points[1][0] && points[1][0] < points[2][0]) {
                    return Err(invalid(
                        data,
                        "CDCL: the three CL values must differ (AVL then ignores the polar)".into(),
                    ));
                }
                let polar = CdClPolar {
                    negative: points[0],
                    minimum: points[1],
                    positive: points[2],
                };
                // Before the first SECTION it is the surface's polar, copied
                // to each section that follows; after, the last section's.
                match draft.sections.last_mut() {
                    Some(section) => section.cd_cl = Some(polar),
                    None => draft.cd_cl = Some(polar),
                }
            }
            "CLAF" => {
                let section = in_section(&mut current, line, "CLAF")?;
                let data = reader.data(line, "CLAF", "CLaf")?;
                let v = numbers(data, 1, 1, "1 number: CLaf")?[0];
                if v > 0.0 && v < 2.0 {
                    section.claf = v;
                } else {
                    // ainput.f: "dCL/da factor must be in the range 0..2 -- Setting factor to 1.0".
                    section.claf = 1.0;
                    warnings.push(Warning {
                        line: data.number,
                        keyword: "CLAF".into(),
                        message: format!(
                            "CLaf = {v} is outside 0 ... 2; 1.0 is used instead, as AVL does"
                        ),
                    });
                }
            }
            "DESI" => {
                in_section(&mut current, line, "DESIGN")?;
                let data = reader.data(line, "DESIGN", "DName Wdes")?;
                let name = data.text.split_whitespace().next().unwrap_or("");
                warnings.push(Warning {
                    line: line.number,
                    keyword: "DESIGN".into(),
                    message: format!(
                        "design variable \"{name}\" is held at 0, AVL's default, so it changes \
                         nothing; sailtrim cannot vary design variables"
                    ),
                });
            }
            "AFIL" => {
                let section = in_section(&mut current, line, "AFILE")?;
                let (x1, x2) = chord_range(line);
                let data = reader.data(line, "AFILE", "an airfoil file name")?;
                let (file, airfoil) = contour_file(data, "AFILE", airfoils)?;
                section.camber = airfoil
                    .camber(x1, x2)
                    .map_err(|e| file_error(data, "AFILE", &file, e))?;
                section.camber_line = Some(data.number);
                if airfoil.format == AirfoilFormat::Lednicer {
                    warnings.push(Warning {
                        line: data.number,
                        keyword: "AFILE".into(),
                        message: format!(
                            "\"{file}\" is in Lednicer's format (point counts, then each surface \
                             from the leading edge); sailtrim reads it as the airfoil, AVL 3.52 reads \
                             the count line as a point, so AVL's camber for this section differs"
                        ),
                    });
                }
                if airfoil.extra_elements {
                    warnings.push(Warning {
                        line: data.number,
                        keyword: "AFILE".into(),
                        message: format!(
                            "\"{file}\" has more than one element; only the first is used (AVL \
                             stops on such a file)"
                        ),
                    });
                }
            }
            "AIRF" => {
                let section = in_section(&mut current, line, "AIRFOIL")?;
                let (x1, x2) = chord_range(line);
                // AVL reads coordinate lines until one is not a number pair,
                // which it then reads as the next keyword (ainput.f, GO TO 11).
                let mut coordinates = String::new();
                while let Some(next) = reader.peek() {
                    let v = leading_numbers(next.text);
                    if v.len() < 2 {
                        break;
                    }
                    coordinates.push_str(next.text);
                    coordinates.push('\n');
                    reader.next();
                }
                let airfoil_error = |source| AvlError::Airfoil {
                    line: line.number,
                    keyword: "AIRFOIL".into(),
                    file: "inline coordinates".into(),
                    source,
                };
                let airfoil = Airfoil::parse(&coordinates).map_err(airfoil_error)?;
                section.camber = airfoil.camber(x1, x2).map_err(airfoil_error)?;
                section.camber_line = Some(line.number);
                if let Some(next) = reader.next() {
                    pending = Some(next);
                }
            }
            "YDUP" => {
                let draft = in_surface(&mut current, line, "YDUPLICATE")?;
                let data = reader.data(line, "YDUPLICATE", "Ydupl")?;
                let v = numbers(data, 1, 1, "1 number: Ydupl")?;
                draft.ydup = Some((v[0], data.number));
            }
            "SCAL" => {
                let draft = in_surface(&mut current, line, "SCALE")?;
                let data = reader.data(line, "SCALE", "Xscale Yscale Zscale")?;
                let v = numbers(data, 3, 3, "3 numbers: Xscale Yscale Zscale")?;
                draft.scale = Some((Vec3::new(v[0], v[1], v[2]), data.number));
            }
            "TRAN" => {
                let draft = in_surface(&mut current, line, "TRANSLATE")?;
                let data = reader.data(line, "TRANSLATE", "dX dY dZ")?;
                let v = numbers(data, 3, 3, "3 numbers: dX dY dZ")?;
                draft.translate = Some(Vec3::new(v[0], v[1], v[2]));
            }
            "ANGL" => {
                let draft = in_surface(&mut current, line, "ANGLE")?;
                let data = reader.data(line, "ANGLE", "dAinc")?;
                let v = numbers(data, 1, 1, "1 number: dAinc")?;
                draft.angle_deg = v[0];
            }
            "SECT" => {
                let draft = in_surface(&mut current, line, "SECTION")?;
                let data = reader.data(line, "SECTION", "Xle Yle Zle Chord Ainc [Nspan Sspace]")?;
                let v = numbers(
                    data,
                    5,
                    7,
                    "5 or 7 numbers: Xle Yle Zle Chord Ainc [Nspan Sspace]",
                )?;
                draft.sections.push(SectionDraft {
                    data_line: data.number,
                    leading_edge: Vec3::new(v[0], v[1], v[2]),
                    chord: v[3],
                    ainc_deg: v[4],
                    nspan: (v.len() == 7).then(|| (v[5], v[6])),
                    camber: Camber::FlatPlate,
                    camber_line: None,
                    controls: Vec::new(),
                    claf: 1.0,
                    cd_cl: draft.cd_cl,
                });
            }
            "NACA" => {
                let section = in_section(&mut current, line, "NACA")?;
                let (x1, x2) = chord_range(line);
                let data = reader.data(line, "NACA", "a NACA designation")?;
                section.camber = naca(data, x1, x2)?;
                section.camber_line = Some(data.number);
            }
            "CONT" => {
                let section = in_section(&mut current, line, "CONTROL")?;
                let data = reader.data(line, "CONTROL", "name gain Xhinge XYZhvec SgnDup")?;
                let control = control(data)?;
                section.controls.push((control, data.number));
            }
            _ => {
                return Err(if starts_with_number(line) {
                    AvlError::Expected {
                        line: line.number,
                        what: "a keyword such as SURFACE or SECTION".to_string(),
                        found: line.text.to_string(),
                    }
                } else {
                    AvlError::UnsupportedKeyword {
                        line: line.number,
                        keyword: word.to_string(),
                        reason: "not an AVL keyword sailtrim knows (it imports SURFACE, \
                                 COMPONENT/INDEX, YDUPLICATE, SCALE, TRANSLATE, ANGLE, SECTION, NACA, \
                                 AIRFOIL, AFILE, CDCL, CLAF, CONTROL, DESIGN, NOWAKE, NOALBE, NOLOAD and BODY)"
                            .into(),
                    }
                });
            }
        }
    }
    if let Some(draft) = current.take() {
        built.push(draft.finish(&header, &mut warnings)?);
    }
    if let Some(done) = body.take() {
        for b in done.finish(&header, &mut warnings)? {
            body_lines.push(done.keyword_line);
            bodies.push(b);
        }
    }
    if built.is_empty() {
        return Err(AvlError::UnexpectedEnd {
            what: "a SURFACE (the file defines no lifting surface)".to_string(),
        });
    }

    let (surfaces, lines): (Vec<Surface>, Vec<SurfaceLines>) = built.into_iter().unzip();
    let geometry = Geometry {
        surfaces,
        bodies,
        reference: Reference {
            area_m2: r[0],
            chord_m: r[1],
            span_m: r[2],
            point_m: Vec3::new(p[0], p[1], p[2]),
            cd_parasite,
        },
    };
    geometry
        .validate(limits)
        .map_err(|e| locate(e, &geometry, limits, &header, &lines, &body_lines))?;

    warnings.sort_by_key(|w| w.line);
    Ok(AvlFile {
        title,
        mach,
        geometry,
        cd_parasite,
        warnings,
    })
}

// ---------------------------------------------------------------------------
// Lines and numbers

#[derive(Debug, Clone, Copy)]
struct Line<'a> {
    /// 1-based line number in the original text.
    number: usize,
    /// Significant text: comment removed, trimmed, non-empty.
    text: &'a str,
}

struct Reader<'a> {
    lines: Vec<Line<'a>>,
    next: usize,
}

impl<'a> Reader<'a> {
    fn new(text: &'a str) -> Self {
        let text = text.strip_prefix('\u{feff}').unwrap_or(text);
        let lines = text
            .lines()
            .enumerate()
            .filter_map(|(i, raw)| {
                let t = raw.trim_start();
                if t.starts_with('#') || t.starts_with('!') {
                    return None;
                }
                let t = t.find('!').map_or(t, |k| &t[..k]).trim_end();
                (!t.is_empty()).then_some(Line {
                    number: i + 1,
                    text: t,
                })
            })
            .collect();
        Reader { lines, next: 0 }
    }

    fn peek(&self) -> Option<Line<'a>> {
        self.lines.get(self.next).copied()
    }

    fn next(&mut self) -> Option<Line<'a>> {
        let line = self.peek()?;
        self.next += 1;
        Some(line)
    }

    fn require(&mut self, what: impl FnOnce() -> String) -> Result<Line<'a>, AvlError> {
        self.next()
            .ok_or_else(|| AvlError::UnexpectedEnd { what: what() })
    }

    /// The data line that must follow `keyword` at `at`.
    fn data(&mut self, at: Line<'_>, keyword: &str, what: &str) -> Result<Line<'a>, AvlError> {
        self.require(|| format!("the data line of {keyword} at line {} ({what})", at.number))
    }
}

fn is_separator(c: char) -> bool {
    c.is_whitespace() || c == ','
}

/// A Fortran-style real: digits, sign, point, exponent `e`/`E`/`d`/`D`; finite.
fn number(token: &str) -> Option<f64> {
    let allowed =
        |c: char| c.is_ascii_digit() || matches!(c, '+' | '-' | '.' | 'e' | 'E' | 'd' | 'D');
    if token.is_empty() || !token.chars().all(allowed) || !token.chars().any(|c| c.is_ascii_digit())
    {
        return None;
    }
    let s: String = token
        .chars()
        .map(|c| if matches!(c, 'd' | 'D') { 'e' } else { c })
        .collect();
    s.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// Whether the first token of `line` is a number (the optional CDp line,
/// or a stray data line where a keyword belongs).
fn starts_with_number(line: Line<'_>) -> bool {
    line.text
        .split(is_separator)
        .find(|t| !t.is_empty())
        .and_then(number)
        .is_some()
}

fn expected(line: Line<'_>, what: &str) -> AvlError {
    AvlError::Expected {
        line: line.number,
        what: what.to_string(),
        found: line.text.to_string(),
    }
}

fn invalid(line: Line<'_>, reason: String) -> AvlError {
    AvlError::Invalid {
        line: line.number,
        reason,
    }
}

/// The numbers at the start of `text`, up to the first token that is not one.
fn leading_numbers(text: &str) -> Vec<f64> {
    text.split(is_separator)
        .filter(|t| !t.is_empty())
        .map_while(number)
        .collect()
}

/// The leading numbers of `line`: at least `min`, of which at most `max` are
/// used. Whatever follows them (more numbers, or free text such as the
/// `| Mach` annotations of AVL's own samples) is ignored, as AVL's
/// list-directed reads and `GETFLT` ignore it.
fn numbers(line: Line<'_>, min: usize, max: usize, what: &str) -> Result<Vec<f64>, AvlError> {
    let mut values = leading_numbers(line.text);
    if values.len() < min {
        return Err(expected(line, what));
    }
    // 5 or 7 (SECTION), 2 or 4 (SURFACE): a count between takes the smaller.
    if max == min + 2 && values.len() == min + 1 {
        values.truncate(min);
    }
    values.truncate(max);
    Ok(values)
}

/// The optional `X1 X2` chord range after a NACA, AIRFOIL or AFILE keyword,
/// clamped to 0 … 1 (ainput.f); the whole chord when absent.
fn chord_range(line: Line<'_>) -> (f64, f64) {
    let rest = line
        .text
        .split_once(char::is_whitespace)
        .map_or("", |(_, r)| r);
    match leading_numbers(rest).as_slice() {
        [a, b, ..] => (a.max(0.0), b.min(1.0)),
        _ => (0.0, 1.0),
    }
}

/// An airfoil file name: between double quotes if there are any (AVL allows
/// blanks in quoted names), else the whole line.
fn file_name(line: Line<'_>) -> Result<String, AvlError> {
    let t = line.text;
    match t.find('"') {
        None => Ok(t.trim().to_string()),
        Some(i) => match t[i + 1..].find('"') {
            Some(j) if j > 0 => Ok(t[i + 1..i + 1 + j].to_string()),
            _ => Err(expected(line, "a file name (unbalanced quotes)")),
        },
    }
}

/// The coordinate file an `AFILE` or `BFILE` data line names, parsed:
/// its name and contour, or the line's error (no text given, or unreadable).
fn contour_file(
    data: Line<'_>,
    keyword: &str,
    files: &dyn Fn(&str) -> Option<String>,
) -> Result<(String, Airfoil), AvlError> {
    let file = file_name(data)?;
    let text = files(&file).ok_or_else(|| AvlError::MissingAirfoil {
        line: data.number,
        keyword: keyword.into(),
        file: file.clone(),
    })?;
    let contour = Airfoil::parse(&text).map_err(|e| file_error(data, keyword, &file, e))?;
    Ok((file, contour))
}

/// A coordinate file that could not be used, at its data line.
fn file_error(data: Line<'_>, keyword: &str, file: &str, source: AirfoilError) -> AvlError {
    AvlError::Airfoil {
        line: data.number,
        keyword: keyword.into(),
        file: file.into(),
        source,
    }
}

/// An integer given as a number (iYsym, iZsym, Lcomp).
fn flag(value: f64, name: &str, line: Line<'_>) -> Result<i64, AvlError> {
    if value.fract() != 0.0 || value.abs() > 1e9 {
        return Err(invalid(
            line,
            format!("{name} must be an integer, got {value}"),
        ));
    }
    Ok(value as i64)
}

/// A vortex count as AVL reads it (`INT(x + 0.001)` of a real), whole and not negative.
fn count(value: f64, name: &str, line: usize) -> Result<usize, AvlError> {
    let whole = value.round();
    if value < 0.0 || (value - whole).abs() > 1e-3 {
        return Err(AvlError::Invalid {
            line,
            reason: format!("{name} must be a whole number of vortices (0 or more), got {value}"),
        });
    }
    Ok(whole as usize)
}

/// Which way a spacing parameter is used: AVL's chordwise distributions
/// (`CSPACER`) are not sailtrim's sine spacings, its spanwise ones (`SPACER`) are.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Direction {
    Chordwise,
    Spanwise,
}

/// AVL spacing parameter → [`Spacing`]; see the module documentation.
fn spacing(value: f64, name: &str, line: usize, direction: Direction) -> Result<Spacing, AvlError> {
    let a = value.abs();
    if a > 3.0 {
        return Err(AvlError::Invalid {
            line,
            reason: format!(
                "{name} = {value} is outside AVL's range -3.0 ... +3.0 (0 or 3 equal, 1 cosine, \
                 2 sine, -2 -sine, blends in between)"
            ),
        });
    }
    Ok(if a == 0.0 || a == 3.0 {
        Spacing::Uniform
    } else if a == 1.0 {
        Spacing::Cosine
    } else if direction == Direction::Spanwise && value == 2.0 {
        Spacing::NegativeSine
    } else if direction == Direction::Spanwise && value == -2.0 {
        Spacing::Sine
    } else {
        Spacing::Avl(value)
    })
}

// ---------------------------------------------------------------------------
// Keyword data

/// `NACA` data: the designation as AVL reads it (`READ(LINE,*) IDES`, an
/// integer: "12" is 0012) and the mean line AVL tabulates from it (ainput.f:
/// the analytic slope at 50 equally spaced points of the x/c range, the range
/// then stretched over the chord), read by Akima's spline as every AVL
/// camber line is.
fn naca(line: Line<'_>, x1: f64, x2: f64) -> Result<Camber, AvlError> {
    const WHAT: &str = "a NACA 4-digit designation such as 4412";
    let digits = line
        .text
        .split(is_separator)
        .find(|t| !t.is_empty())
        .unwrap_or("");
    if digits.is_empty() || !digits.chars().all(|c| c.is_ascii_digit()) {
        return Err(expected(line, WHAT));
    }
    if digits.len() > 4 {
        return Err(invalid(
            line,
            format!("NACA {digits}: only 4-digit camber lines are supported (as in AVL)"),
        ));
    }
    let ides: u32 = digits.parse().map_err(|_| expected(line, WHAT))?;
    let m = f64::from(ides / 1000) / 100.0;
    let p = f64::from((ides % 1000) / 100) / 10.0;
    if m == 0.0 {
        return Ok(Camber::FlatPlate);
    }
    const N: usize = 50;
    let mut x = Vec::with_capacity(N);
    let mut slope = Vec::with_capacity(N);
    for i in 0..N {
        let xf = x1 + (x2 - x1) * i as f64 / (N - 1) as f64;
        let s = if xf < p {
            m * 2.0 * (p - xf) / (p * p)
        } else if xf > p {
            m * 2.0 * (p - xf) / ((1.0 - p) * (1.0 - p))
        } else {
            0.0
        };
        x.push(xf);
        slope.push(s);
    }
    let (a, d) = (x[0], x[N - 1] - x[0]);
    let d = if d == 0.0 { 1.0 } else { d };
    for v in &mut x {
        *v = (*v - a) / d;
    }
    Ok(Camber::Table(Arc::new(SlopeTable { x, slope })))
}

/// The largest `CONTROL` gain accepted, in either sense.
const MAX_CONTROL_GAIN: f64 = 1.0e4;

/// `CONTROL` data: a name and up to 6 numbers, defaults as in ainput.f
/// (gain 1, Xhinge 0, hinge vector 0 0 0, SgnDup 1).
fn control(line: Line<'_>) -> Result<SectionControl, AvlError> {
    let (name, rest) = line
        .text
        .split_once(|c: char| c.is_whitespace())
        .unwrap_or((line.text, ""));
    let v = leading_numbers(rest);
    let get = |i: usize, default: f64| v.get(i).copied().unwrap_or(default);
    let axis = if v.len() >= 5 {
        Vec3::new(v[2], v[3], v[4])
    } else {
        Vec3::zeros()
    };
    // Degrees of deflection per unit of the control variable: AVL's files
    // use ±1 or a unit conversion (57.3); far beyond, the derivatives stop
    // being numbers (a gain of 1e308 made every control derivative infinite).
    let gain = get(0, 1.0);
    if gain.abs() > MAX_CONTROL_GAIN {
        return Err(AvlError::Expected {
            line: line.number,
            what: format!(
                "a CONTROL gain within ±{MAX_CONTROL_GAIN} (degrees of deflection per unit of the control)"
            ),
            found: line.text.to_string(),
        });
    }
    Ok(SectionControl {
        name: name.to_string(),
        hinge_chord_fraction: get(1, 0.0),
        gain,
        hinge_axis: (axis != Vec3::zeros()).then_some(axis),
        duplicate_sign: get(5, 1.0),
    })
}

// ---------------------------------------------------------------------------
// Surfaces

/// A `BODY` block as read so far (ainput.f): AVL builds the body
/// (`MAKEBODY`, then `BDUPL` for YDUPLICATE) when the block ends, so the
/// order of its keywords does not matter.
struct BodyDraft {
    keyword_line: usize,
    data_line: usize,
    name: String,
    nodes: i64,
    spacing: f64,
    /// `Xscale Yscale Zscale` and the line they came from.
    scale: (Vec3, usize),
    translate: Vec3,
    ydup: Option<(f64, usize)>,
    /// The BFILE's thread line and diameter, and the BFILE's data line.
    shape: Option<(ContourLine, usize)>,
}

impl BodyDraft {
    /// Reads `key` if it belongs to a body; `false` ends the block.
    fn read(
        &mut self,
        key: &str,
        line: Line<'_>,
        reader: &mut Reader<'_>,
        airfoils: &dyn Fn(&str) -> Option<String>,
        warnings: &mut Vec<Warning>,
    ) -> Result<bool, AvlError> {
        match key {
            "TRAN" => {
                let data = reader.data(line, "TRANSLATE", "dX dY dZ")?;
                let v = numbers(data, 3, 3, "3 numbers: dX dY dZ")?;
                self.translate = Vec3::new(v[0], v[1], v[2]);
            }
            "SCAL" => {
                let data = reader.data(line, "SCALE", "Xscale Yscale Zscale")?;
                let v = numbers(data, 3, 3, "3 numbers: Xscale Yscale Zscale")?;
                self.scale = (Vec3::new(v[0], v[1], v[2]), data.number);
            }
            "YDUP" => {
                let data = reader.data(line, "YDUPLICATE", "Ydupl")?;
                let v = numbers(data, 1, 1, "1 number: Ydupl")?;
                self.ydup = Some((v[0], data.number));
            }
            "BSEC" => {
                reader.data(line, "BSEC", "x y z ry [rz]")?;
                warnings.push(Warning {
                    line: line.number,
                    keyword: "BSEC".into(),
                    message: "BSEC is read and not used, as in AVL 3.52, whose MAKEBODY takes the \
                              body's shape from its BFILE alone"
                        .into(),
                });
            }
            "BFIL" => {
                // ainput.f 3.52: an `xfmin xfmax` on the keyword line is read
                // and not used for a body.
                let data = reader.data(line, "BFILE", "a body file name")?;
                let (file, contour) = contour_file(data, "BFILE", airfoils)?;
                if contour.format == AirfoilFormat::Lednicer {
                    return Err(invalid(
                        data,
                        format!(
                            "BFILE \"{file}\" is in Lednicer's format (point counts, then each side \
                             from the nose), which AVL 3.52 misreads as a contour; give the side view \
                             as one contour from tail over the top to the nose and back underneath"
                        ),
                    ));
                }
                if contour.extra_elements {
                    warnings.push(Warning {
                        line: data.number,
                        keyword: "BFILE".into(),
                        message: format!(
                            "\"{file}\" has more than one element; only the first is the body's \
                             side view"
                        ),
                    });
                }
                let shape = contour
                    .body_line()
                    .map_err(|e| file_error(data, "BFILE", &file, e))?;
                self.shape = Some((shape, data.number));
            }
            _ => return Ok(false),
        }
        Ok(true)
    }

    /// The body's line of nodes as AVL 3.52's `MAKEBODY` lays it, and its
    /// images: a YDUPLICATE copy, or under `iYsym = 1` the mirror image
    /// (a body on the plane as two halves, `SRDSET`'s `SDFAC`).
    fn finish(&self, header: &Header, warnings: &mut Vec<Warning>) -> Result<Vec<Body>, AvlError> {
        let at = |line| Line {
            number: line,
            text: "",
        };
        let Some((shape, _)) = &self.shape else {
            return Err(invalid(
                at(self.keyword_line),
                format!(
                    "BODY \"{}\" has no BFILE: AVL 3.52 gives such a body no defined shape (its \
                     MAKEBODY reads arrays that were never set); give the body's side view in a BFILE",
                    self.name
                ),
            ));
        };
        if self.nodes < 2 {
            warnings.push(Warning {
                line: self.data_line,
                keyword: "BODY".into(),
                message: format!(
                    "body \"{}\" has Nbody = {}: AVL lays no segment on it, so it changes nothing",
                    self.name, self.nodes
                ),
            });
            return Ok(Vec::new());
        }
        let count = if self.nodes > MAX_BODY_NODES as i64 {
            warnings.push(Warning {
                line: self.data_line,
                keyword: "BODY".into(),
                message: format!(
                    "body \"{}\": Nbody = {} is more than AVL's {MAX_BODY_NODES} nodes; \
                     {MAX_BODY_NODES} are used, as AVL does",
                    self.name, self.nodes
                ),
            });
            MAX_BODY_NODES
        } else {
            self.nodes as usize
        };
        let (scale, scale_line) = self.scale;
        if scale.y * scale.z < 0.0 {
            return Err(invalid(
                at(scale_line),
                format!(
                    "body \"{}\": Yscale and Zscale of opposite signs give no radius \
                     (AVL takes sqrt(Yscale*Zscale))",
                    self.name
                ),
            ));
        }
        if scale.y * scale.z == 0.0 {
            warnings.push(Warning {
                line: scale_line,
                keyword: "BODY".into(),
                message: format!(
                    "body \"{}\": Yscale or Zscale is 0, so its radius is 0 and it changes nothing",
                    self.name
                ),
            });
        }
        let spacing = Spacing::Avl(self.spacing);
        let (x, thread, diameter) = (&shape.x, &shape.camber, &shape.thickness);
        let (x0, x1) = (x[0], x[x.len() - 1]);
        let radius_scale = (scale.y * scale.z).sqrt();
        let mut nodes_m = Vec::with_capacity(count);
        let mut radii_m = Vec::with_capacity(count);
        for k in 0..count {
            let t = match k {
                0 => 0.0,
                k if k + 1 == count => 1.0,
                k => spacing.edge(k, count - 1),
            };
            let xb = x0 + (x1 - x0) * t;
            let z = akima(x, thread, xb).0;
            let d = akima(x, diameter, xb).0;
            nodes_m.push(Vec3::new(
                self.translate.x + scale.x * xb,
                self.translate.y,
                self.translate.z + scale.z * z,
            ));
            // Only r² enters AVL's body, so the sign of an interpolated
            // diameter (a dip below 0 at the nose) does not matter.
            radii_m.push((radius_scale * 0.5 * d).abs());
        }
        let body = Body {
            name: self.name.clone(),
            nodes_m,
            radii_m,
            strength: 1.0,
        };
        let y = self.translate.y;
        let mut out = Vec::new();
        if header.mirror_about_y0 {
            if let Some((_, line)) = self.ydup {
                return Err(invalid(
                    at(line),
                    "YDUPLICATE of a body with iYsym = 1 is not supported (AVL refuses \
                     YDUPLICATE 0.0 there as redundant)"
                        .into(),
                ));
            }
            // aic.f SRDSET: a body whose nose is within 0.1 % of its length
            // of the plane, or on its far side, carries half strength and
            // its image the other half (AVL then doubles the half's force;
            // here body and image each carry theirs).
            let length = (body.nodes_m[count - 1].x - body.nodes_m[0].x).abs();
            if y == 0.0 {
                out.push(body);
            } else {
                let strength = if y <= 0.001 * length { 0.5 } else { 1.0 };
                if y < 0.0 && y < -0.001 * length {
                    warnings.push(Warning {
                        line: self.keyword_line,
                        keyword: "BODY".into(),
                        message: format!(
                            "body \"{}\" lies on the y < 0 side with iYsym = 1: AVL 3.52 gives it \
                             and its image half strength each (its SDFAC rule for bodies on the \
                             plane), as sailtrim does here; put it at y > 0 for two whole bodies",
                            self.name
                        ),
                    });
                }
                let body = Body { strength, ..body };
                let image = body.mirrored(0.0);
                out.extend([body, image]);
            }
        } else if let Some((y0, line)) = self.ydup {
            if y0 == 0.0 && y == 0.0 {
                return Err(invalid(
                    at(line),
                    "YDUPLICATE 0.0 of a body on y = 0 would put a second body on the first \
                     (AVL 3.52: \"Cannot duplicate body on symmetry plane\")"
                        .into(),
                ));
            }
            if y0 == y && y != 0.0 {
                return Err(invalid(
                    at(line),
                    format!(
                        "YDUPLICATE {y0} of a body at y = {y} lays the image on the body itself"
                    ),
                ));
            }
            let image = body.mirrored(y0);
            out.extend([body, image]);
        } else {
            out.push(body);
        }
        warnings.push(Warning {
            line: self.keyword_line,
            keyword: "BODY".into(),
            message: format!(
                "body \"{}\" is modelled as AVL 3.52's slender body: a line of {count} nodes \
                 carrying sources and cross-flow doublets set by the onset flow alone; their \
                 velocity enters the surfaces' flow tangency but not their forces (AVL's default, \
                 LNFLD_WV off), the body's own force comes from its sources, and the Trefftz \
                 plane does not see it (CDi excludes it; CD includes it). This slender-body model \
                 is itself an approximation of a fuselage: it neither feels the surfaces nor \
                 carries their lift, and has no viscous drag (AVL's CDp is the place for that). \
                 sailtrim's derivatives are exact, where AVL's reported CL_alpha leaves out the \
                 body force's turn with alpha and, at Mach > 0, its body-force derivatives leave \
                 out 1/beta in x",
                self.name
            ),
        });
        Ok(out)
    }
}

struct Header {
    mirror_about_y0: bool,
    sym_line: usize,
    ref_line: usize,
    point_line: usize,
}

struct SectionDraft {
    data_line: usize,
    leading_edge: Vec3,
    chord: f64,
    ainc_deg: f64,
    /// `Nspan Sspace` as given (the values are checked only where used).
    nspan: Option<(f64, f64)>,
    camber: Camber,
    camber_line: Option<usize>,
    controls: Vec<(SectionControl, usize)>,
    /// CLAF, already checked (1.0 when absent or out of range).
    claf: f64,
    cd_cl: Option<CdClPolar>,
}

struct SurfaceDraft {
    keyword_line: usize,
    data_line: usize,
    name: String,
    chordwise_panels: usize,
    chordwise_spacing: Spacing,
    /// Surface-wide `Nspan Sspace`, if given and `Nspan` is not 0.
    spanwise: Option<(usize, Spacing)>,
    /// AVL's surface number (1-based, images counted).
    avl_index: usize,
    component: Option<i64>,
    /// A CDCL given before the first SECTION.
    cd_cl: Option<CdClPolar>,
    options: SurfaceOptions,
    ydup: Option<(f64, usize)>,
    scale: Option<(Vec3, usize)>,
    translate: Option<Vec3>,
    angle_deg: f64,
    sections: Vec<SectionDraft>,
}

/// Where each imported value of a surface came from, for [`locate`].
struct SurfaceLines {
    keyword: usize,
    data: usize,
    spanwise: usize,
    mirror: usize,
    sections: Vec<SectionLines>,
}

struct SectionLines {
    data: usize,
    chord: usize,
    camber: usize,
    controls: Vec<usize>,
}

fn in_surface<'d>(
    current: &'d mut Option<SurfaceDraft>,
    line: Line<'_>,
    keyword: &str,
) -> Result<&'d mut SurfaceDraft, AvlError> {
    current.as_mut().ok_or_else(|| {
        invalid(
            line,
            format!("{keyword} outside a SURFACE: it must follow a SURFACE keyword and its data"),
        )
    })
}

fn in_section<'d>(
    current: &'d mut Option<SurfaceDraft>,
    line: Line<'_>,
    keyword: &str,
) -> Result<&'d mut SectionDraft, AvlError> {
    current
        .as_mut()
        .and_then(|s| s.sections.last_mut())
        .ok_or_else(|| {
            invalid(
                line,
                format!(
                    "{keyword} before any SECTION: it must follow a SECTION of the current SURFACE"
                ),
            )
        })
}

impl SurfaceDraft {
    /// Reads the name and `Nchord Cspace [Nspan Sspace]` lines after `SURFACE` at `line`.
    fn read(line: Line<'_>, reader: &mut Reader<'_>) -> Result<SurfaceDraft, AvlError> {
        let name = reader
            .data(line, "SURFACE", "the surface name")?
            .text
            .to_string();
        let data = reader.data(line, "SURFACE", "Nchord Cspace [Nspan Sspace]")?;
        let v = numbers(data, 2, 4, "2 or 4 numbers: Nchord Cspace [Nspan Sspace]")?;
        let chordwise_panels = count(v[0], "Nchord", data.number)?;
        let chordwise_spacing = spacing(v[1], "Cspace", data.number, Direction::Chordwise)?;
        let spanwise = if v.len() == 4 {
            match count(v[2], "Nspan", data.number)? {
                0 => None,
                n => Some((
                    n,
                    spacing(v[3], "Sspace", data.number, Direction::Spanwise)?,
                )),
            }
        } else {
            None
        };
        Ok(SurfaceDraft {
            keyword_line: line.number,
            data_line: data.number,
            name,
            chordwise_panels,
            chordwise_spacing,
            spanwise,
            avl_index: 0,
            component: None,
            cd_cl: None,
            options: SurfaceOptions::default(),
            ydup: None,
            scale: None,
            translate: None,
            angle_deg: 0.0,
            sections: Vec::new(),
        })
    }

    fn finish(
        self,
        header: &Header,
        warnings: &mut Vec<Warning>,
    ) -> Result<(Surface, SurfaceLines), AvlError> {
        let (scale, scale_line) = self
            .scale
            .map_or((Vec3::new(1.0, 1.0, 1.0), None), |(v, l)| (v, Some(l)));
        let translate = self.translate.unwrap_or(Vec3::zeros());
        let scaled = |v: Vec3| Vec3::new(v.x * scale.x, v.y * scale.y, v.z * scale.z);

        let (spanwise_panels, spanwise_spacing, spanwise_line, layout) = match self.spanwise {
            Some((n, s)) => {
                // AVL lays the spacing along the y–z arc of the sections as
                // written, before SCALE (amake.f MAKESURF):
                //       DY = XYZLES(2,ISEC, ISURF) - XYZLES(2,ISEC-1, ISURF)
                //       DZ = XYZLES(3,ISEC, ISURF) - XYZLES(3,ISEC-1, ISURF)
                //       YZLEN(ISEC) = YZLEN(ISEC-1) + SQRT(DY*DY + DZ*DZ)
                // (the strips are placed on the scaled XYZLEL afterwards).
                let mut arc = Vec::with_capacity(self.sections.len());
                let mut total = 0.0;
                for (k, sec) in self.sections.iter().enumerate() {
                    if k > 0 {
                        let a = self.sections[k - 1].leading_edge;
                        let b = sec.leading_edge;
                        total += (b.y - a.y).hypot(b.z - a.z);
                    }
                    arc.push(total);
                }
                // Equal |Yscale| and |Zscale| keep the arc's proportions.
                let section_arc = (scale.y.abs() != scale.z.abs()).then_some(arc);
                (
                    n,
                    s,
                    self.data_line,
                    SpanwiseLayout::WholeSurface { section_arc },
                )
            }
            None => self.per_section_spanwise()?,
        };
        if scale.x != 1.0
            && self
                .sections
                .iter()
                .any(|s| s.controls.iter().any(|(c, _)| c.hinge_axis.is_none()))
        {
            warnings.push(Warning {
                line: scale_line.unwrap_or(self.keyword_line),
                keyword: "SCALE".into(),
                message: format!(
                    "surface \"{}\": with Xscale = {} AVL scales the chordwise part of a default \
                     hinge axis (XYZhvec 0 0 0) twice; sailtrim runs the axis along the scaled hinge \
                     line, so control derivatives may differ slightly where the hinge is swept",
                    self.name, scale.x
                ),
            });
        }

        let mirror_line = match self.ydup {
            Some((_, line)) if header.mirror_about_y0 => {
                return Err(AvlError::Invalid {
                    line,
                    reason: "YDUPLICATE can only be used with iYsym = 0 (avl_doc); with iYsym = 1 \
                             every surface is already mirrored about y = 0"
                        .to_string(),
                });
            }
            Some((_, line)) => line,
            None => header.sym_line,
        };
        let mirror_y_m = match self.ydup {
            Some((y, _)) => Some(y),
            None => header.mirror_about_y0.then_some(0.0),
        };

        let mut sections = Vec::with_capacity(self.sections.len());
        let mut section_lines = Vec::with_capacity(self.sections.len());
        for s in self.sections {
            let options = SectionOptions {
                lift_slope_factor: s.claf,
                cd_cl_polar: s.cd_cl,
            };
            let chord_m = s.chord * scale.x;
            let chord_line = match scale_line {
                Some(l) if s.chord > 0.0 && chord_m <= 0.0 => l,
                _ => s.data_line,
            };
            section_lines.push(SectionLines {
                data: s.data_line,
                chord: chord_line,
                camber: s.camber_line.unwrap_or(s.data_line),
                controls: s.controls.iter().map(|(_, l)| *l).collect(),
            });
            sections.push(Section {
                leading_edge_m: scaled(s.leading_edge) + translate,
                chord_m,
                twist_rad: (s.ainc_deg + self.angle_deg).to_radians(),
                camber: s.camber,
                controls: s
                    .controls
                    .into_iter()
                    .map(|(c, _)| SectionControl {
                        hinge_axis: c.hinge_axis.map(scaled),
                        ..c
                    })
                    .collect(),
                options,
            });
        }

        if let Some(y0) = mirror_y_m {
            let extent = sections.iter().map(|s| s.chord_m.abs()).fold(0.0, f64::max);
            let tol = 1e-9 * extent.max(1e-12);
            let above = sections.iter().any(|s| s.leading_edge_m.y - y0 > tol);
            let below = sections.iter().any(|s| s.leading_edge_m.y - y0 < -tol);
            if sections.len() >= 2 && (above == below) {
                let how = if above {
                    "has sections on both sides of"
                } else {
                    "lies in"
                };
                return Err(AvlError::Invalid {
                    line: mirror_line,
                    reason: format!(
                        "surface \"{}\" {how} its mirror plane y = {y0}, so its mirror image would overlap it",
                        self.name
                    ),
                });
            }
        }

        let lines = SurfaceLines {
            keyword: self.keyword_line,
            data: self.data_line,
            spanwise: spanwise_line,
            mirror: mirror_line,
            sections: section_lines,
        };
        let surface = Surface {
            name: self.name,
            sections,
            chordwise_panels: self.chordwise_panels,
            chordwise_spacing: self.chordwise_spacing,
            spanwise_panels,
            spanwise_spacing,
            mirror_y_m,
            profile_polar: None,
            options: SurfaceOptions {
                spanwise_layout: layout,
                component: Some(match self.component {
                    // Negative or huge indices cannot collide with the
                    // surface numbers AVL gives by default.
                    Some(c) => usize::try_from(c).unwrap_or(usize::MAX / 2),
                    None => self.avl_index,
                }),
                mirror_is_symmetry_image: header.mirror_about_y0,
                ..self.options
            },
        };
        Ok((surface, lines))
    }

    /// AVL's per-section layout: each section but the last gives the strips
    /// to the next one (a section without `Nspan Sspace` gives none: AVL
    /// leaves a gap there); the last section's values are ignored, as in AVL.
    fn per_section_spanwise(&self) -> Result<(usize, Spacing, usize, SpanwiseLayout), AvlError> {
        let Some((_last, starts)) = self.sections.split_last() else {
            // No section: validation reports the surface.
            return Ok((
                0,
                Spacing::default(),
                self.data_line,
                SpanwiseLayout::PerSegment(vec![]),
            ));
        };
        let mut list = Vec::with_capacity(starts.len());
        let mut total = 0usize;
        for s in starts {
            let (strips, sp) = match s.nspan {
                None => (0, Spacing::Uniform),
                Some((n, sspace)) => (
                    count(n, "Nspan", s.data_line)?,
                    spacing(sspace, "Sspace", s.data_line, Direction::Spanwise)?,
                ),
            };
            total = total.saturating_add(strips);
            list.push(SegmentStrips {
                strips,
                spacing: sp,
            });
        }
        let line = starts.first().map_or(self.data_line, |s| s.data_line);
        if total == 0 && !starts.is_empty() {
            return Err(AvlError::Invalid {
                line,
                reason: format!(
                    "the SURFACE line (line {}) gives no Nspan Sspace and no SECTION does either, so \
                     the surface has no spanwise strips: give Nspan Sspace on the SURFACE line or on \
                     the sections (Xle Yle Zle Chord Ainc Nspan Sspace)",
                    self.data_line
                ),
            });
        }
        let first = list.first().map_or(Spacing::default(), |s| s.spacing);
        Ok((total, first, line, SpanwiseLayout::PerSegment(list)))
    }
}

/// Maps a validation error back to the line its value came from.
fn locate(
    error: GeometryError,
    geometry: &Geometry,
    limits: &GeometryLimits,
    header: &Header,
    lines: &[SurfaceLines],
    body_lines: &[usize],
) -> AvlError {
    let at = error.location();
    if let Some(line) = at.body.and_then(|b| body_lines.get(b)) {
        return AvlError::Geometry {
            line: *line,
            source: error,
        };
    }
    let line = if let GeometryError::TooManyPanels { .. } = error {
        // The surface whose panels take the total over the limit.
        let mut total = 0usize;
        let index = geometry
            .surfaces
            .iter()
            .position(|s| {
                total = total.saturating_add(s.panel_count());
                total > limits.max_panels
            })
            .unwrap_or(lines.len() - 1);
        lines[index].data
    } else {
        match (at.surface, at.section, at.control) {
            (None, _, _) if at.field == "reference.point_m" => header.point_line,
            (None, _, _) if at.field.starts_with("reference") => header.ref_line,
            (None, _, _) => lines[0].keyword,
            (Some(s), None, _) => {
                let l = &lines[s];
                match at.field {
                    "chordwise_panels" => l.data,
                    "spanwise_panels" => l.spanwise,
                    "mirror_y_m" => l.mirror,
                    _ => l.keyword,
                }
            }
            (Some(s), Some(k), None) => {
                let l = &lines[s].sections[k];
                match at.field {
                    "chord_m" => l.chord,
                    "camber" => l.camber,
                    _ => l.data,
                }
            }
            (Some(s), Some(k), Some(c)) => lines[s].sections[k].controls[c],
        }
    };
    AvlError::Geometry {
        line,
        source: error,
    }
}
