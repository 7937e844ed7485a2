//! A data file named by a String parameter, as loaded: the parameter value it was loaded for, the
//! resolved path, the text (kept so that a serialized FMU state is self-contained and does not
//! depend on the file still being there) and the parsed content.

use std::fmt::Display;
use std::path::{Path, PathBuf};

use super::bytes::{ByteReader, ByteWriter};
use super::uri::resolve_file_parameter;

#[derive(Debug, Clone, PartialEq)]
pub struct DataFile<T> {
    /// The parameter value it was loaded for.
    pub requested: String,
    pub path: PathBuf,
    pub text: String,
    pub data: T,
}

impl<T> DataFile<T> {
    /// Resolves parameter `name` = `value` (see [`resolve_file_parameter`]), reads and parses the
    /// file; errors name the parameter and the file (and the parser's line).
    pub fn load<E: Display>(
        name: &str,
        value: &str,
        resources: Option<&Path>,
        default_file: &str,
        parse: impl Fn(&str, &Path) -> Result<T, E>,
    ) -> Result<Self, String> {
        let path = resolve_file_parameter(name, value, resources, default_file)?;
        let text = std::fs::read_to_string(&path)
            .map_err(|e| format!("{name}: cannot read '{}': {e}", path.display()))?;
        let data = parse(&text, &path).map_err(|e| format!("{name}: {e}"))?;
        Ok(Self {
            requested: value.to_owned(),
            path,
            text,
            data,
        })
    }

    pub fn write(&self, w: &mut ByteWriter) {
        w.str(&self.requested)
            .str(&self.path.to_string_lossy())
            .str(&self.text);
    }

    /// Inverse of [`DataFile::write`]: re-parses the stored text, not the file.
    pub fn read<E: Display>(
        r: &mut ByteReader,
        parse: impl Fn(&str, &Path) -> Result<T, E>,
    ) -> Result<Self, String> {
        let requested = r.str("data file parameter")?;
        let path = PathBuf::from(r.str("data file path")?);
        let text = r.str("data file text")?;
        let data = parse(&text, &path).map_err(|e| format!("serialized state: {e}"))?;
        Ok(Self {
            requested,
            path,
            text,
            data,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str, _: &Path) -> Result<usize, String> {
        text.trim()
            .parse()
            .map_err(|_| format!("'{}' is not a count", text.trim()))
    }

    #[test]
    fn load_write_read_round_trip_and_errors_name_parameter_and_file() {
        let dir = std::env::temp_dir().join(format!("icedsection-datafile-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("n.txt"), "42\n").unwrap();
        let f = DataFile::load("count_file", "n.txt", Some(&dir), "d.txt", parse).unwrap();
        assert_eq!((f.data, f.requested.as_str()), (42, "n.txt"));
        let mut w = ByteWriter::default();
        f.write(&mut w);
        std::fs::remove_file(dir.join("n.txt")).unwrap();
        let g = DataFile::read(&mut ByteReader::new(&w.bytes), parse).unwrap();
        assert_eq!(f, g);
        let e = DataFile::load("count_file", "n.txt", Some(&dir), "d.txt", parse).unwrap_err();
        assert!(
            e.starts_with("count_file: cannot read") && e.contains("n.txt"),
            "{e}"
        );
        std::fs::write(dir.join("bad.txt"), "x").unwrap();
        let e = DataFile::load("count_file", "bad.txt", Some(&dir), "d.txt", parse).unwrap_err();
        assert_eq!(e, "count_file: 'x' is not a count");
    }
}
