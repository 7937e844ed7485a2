//! The section FMU's shared library: the FMI 2.0 co-simulation API for [`SectionModel`].
use icedsection::section::SectionModel;

icedsection::export_fmi2!(SectionModel);
