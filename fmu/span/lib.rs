//! The cable-span FMU's shared library: the FMI 2.0 co-simulation API for [`SpanModel`].
use icedsection::span::SpanModel;

icedsection::export_fmi2!(SpanModel);
