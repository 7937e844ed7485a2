//! Packaging: `modelDescription.xml` generated from the variable table, the documentation page,
//! and the `.fmu` zip archive.

pub mod archive;
pub mod documentation;
pub mod model_description;
pub mod model_description3;

use std::path::{Path, PathBuf};

use crate::fmi2::model::ModelInfo;

/// One FMU this crate can build.
pub struct FmuKind {
    /// Name used on the command line.
    pub key: &'static str,
    pub info: &'static ModelInfo,
    /// Cargo package of its cdylib and the library file name it produces.
    pub cargo_package: &'static str,
    pub library_file: &'static str,
    /// Resource files, relative to the repository root.
    pub resources: &'static [&'static str],
    pub documentation_intro: &'static str,
}

pub const SECTION_DOC: &str = include_str!("section_doc.html");
pub const WIND_DOC: &str = include_str!("wind_doc.html");
pub const TOWER_DOC: &str = "<p>Three uncoupled spring-mass-damper oscillators (x, y, z up) for \
    the point that carries a span of cable: M x'' + 2 zeta M omega x' + M omega^2 x = span_length * \
    R_x + F_x (likewise y; z has only F_z). With the section: wire IcedSection.R_x/R_y to R_x/R_y \
    and x, y, vx, vy back to IcedSection.x_s, y_s, vx_s, vy_s. With the span: wire \
    CableSpan.F_A_X/Y/Z to F_x/F_y/F_z and x, y, z, vx, vy, vz back to X_A, Y_A, Z_A, vX_A, vY_A, \
    vZ_A (likewise end B); the tower then also carries half the span's weight (static deflection \
    F_z/(M omega_z^2)). Inputs are held constant over a communication step; outputs are states (no \
    direct feedthrough, so the loop has no algebraic dependency).</p>";

pub const SPAN_DOC: &str = "<p>An inclined, shallow, elastic iced cable span between two \
    supports A and B (seed 002 rebuilt from Irvine & Caughey 1974 and Luongo, Zulli & Piccardo \
    2007-2009): sine modes in-plane, out-of-plane and in twist on top of the quasi-static shape \
    that carries the support motion, quasi-static stretching (dynamic tension h), ice \
    eccentricity, and the IcedSection quasi-steady loads at Gauss points along the span. Connect \
    a tower's displacement and velocity to X_A..vZ_A (X_B..vZ_B) and F_A_* (F_B_*) to the tower's \
    force input. End inputs are held to first order over a communication step.</p>";
pub const ROTORCRAFT_DOC: &str = "<p>Linear longitudinal model of a rotorcraft (gyromill) \
    hovering in still air on a straight, inextensible tether (seed 001, Eq. 24): degrees of \
    freedom pitch theta and cable angle alpha_c, inputs the collective and tailplane perturbations. \
    Earth axes x horizontal, z up; theta turns the body clockwise in the x-z plane (thrust towards \
    +x); the cable angle is measured above +x, 90 deg in equilibrium, and the output alpha_c is \
    its perturbation: positive swings the machine towards -x (Eq. 7). Rotor derivatives x_u, z_w, x_q, z_theta0 from blade-element / \
    momentum theory (Bramwell), the attachment point trims hover: l_p = l_r Gamma/(Gamma - 1). \
    Lengths in rotor radii. Inputs are held over a communication step; delta_F_c depends on them \
    directly. See docs/rotorcraft.md in the source repository.</p>";

/// Every FMU of this repository.
pub fn fmu_kinds() -> Vec<FmuKind> {
    vec![
        FmuKind {
            key: "section",
            info: &crate::section::variables::INFO,
            cargo_package: "icedsection-fmu",
            library_file: "libicedsection_fmu.so",
            resources: &[
                "fmu/resources/iced_conductor_illustrative.csv",
                "fmu/resources/crescent_illustrative.toml",
                "fmu/resources/ring_illustrative.toml",
                "fmu/resources/d_shape_illustrative.toml",
                "fmu/resources/wing_illustrative.toml",
                "fmu/resources/square_prism.toml",
            ],
            documentation_intro: SECTION_DOC,
        },
        FmuKind {
            key: "span",
            info: &crate::span::variables::INFO,
            cargo_package: "icedsection-span-fmu",
            library_file: "libicedsection_span_fmu.so",
            resources: &["fmu/resources/iced_conductor_illustrative.csv"],
            documentation_intro: SPAN_DOC,
        },
        FmuKind {
            key: "tower",
            info: &crate::tower::variables::INFO,
            cargo_package: "icedsection-tower-fmu",
            library_file: "libicedsection_tower_fmu.so",
            resources: &[],
            documentation_intro: TOWER_DOC,
        },
        FmuKind {
            key: "wind",
            info: &crate::wind::variables::INFO,
            cargo_package: "icedsection-wind-fmu",
            library_file: "libicedsection_wind_fmu.so",
            resources: &["fmu/resources/wind/example_wind_record.csv"],
            documentation_intro: WIND_DOC,
        },
        FmuKind {
            key: "rotorcraft",
            info: &crate::rotorcraft::variables::INFO,
            cargo_package: "icedsection-rotorcraft-fmu",
            library_file: "libicedsection_rotorcraft_fmu.so",
            resources: &[],
            documentation_intro: ROTORCRAFT_DOC,
        },
    ]
}

/// Path of the committed modelDescription.xml copy for a model, in the repository at `root`
/// (the caller's `env!("CARGO_MANIFEST_DIR")`: taking it here would put the build path into
/// every FMU library, which links this module).
pub fn committed_model_description(root: &Path, info: &ModelInfo) -> PathBuf {
    root.join("modelDescription")
        .join(format!("{}.xml", info.model_identifier))
}
