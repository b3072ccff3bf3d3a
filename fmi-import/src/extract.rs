//! Safe extraction of an FMU archive: no absolute paths, no `..`, no links, bounded size.

use std::io::{Read, Write};
use std::path::{Component, Path, PathBuf};

use crate::error::{Error, ErrorKind, Result};
use crate::mapped_file::MappedFile;
use crate::temp_dir::TempDir;

/// Largest total unpacked size accepted by default (2 GiB).
pub const DEFAULT_SIZE_LIMIT: u64 = 2 << 30;

/// The prefix of the folders FMUs are unpacked into; the owning process id follows it.
pub const FOLDER_PREFIX: &str = "quadfmi-fmu";

fn archive_error(path: &Path, message: impl std::fmt::Display) -> Error {
    Error::new(ErrorKind::Archive, format!("{}: {message}", path.display()))
}

/// Turns an archive entry name into a relative path, or refuses it.
fn safe_relative_path(name: &str) -> Option<PathBuf> {
    if name.contains('\\') && name.contains("..") {
        return None;
    }
    let path = Path::new(name);
    let mut out = PathBuf::new();
    for component in path.components() {
        match component {
            Component::Normal(part) => out.push(part),
            Component::CurDir => {}
            Component::ParentDir | Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    Some(out)
}

/// Unpacks `archive` into a new temporary folder, refusing unsafe entries and archives
/// larger than `size_limit` bytes once unpacked. The folder is removed again on any error.
pub fn extract(archive: &Path, size_limit: u64) -> Result<TempDir> {
    extract_reading(archive, size_limit, Path::new(""), |_| ()).map(|(dir, ())| dir)
}

/// Like [`extract`], also handing the contents of the entry `kept` (a relative path, as
/// `modelDescription.xml`; `None` if the archive has none) to `read`: its file as written,
/// mapped into memory (see `MappedFile`).
pub fn extract_reading<T>(
    archive: &Path,
    size_limit: u64,
    kept: &Path,
    read: impl FnOnce(Option<&[u8]>) -> T,
) -> Result<(TempDir, T)> {
    let file = std::fs::File::open(archive).map_err(|e| Error::io(archive, "cannot open FMU", e))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| archive_error(archive, format!("not a valid zip archive ({e})")))?;
    let dir = TempDir::new(FOLDER_PREFIX)?;
    let mut total: u64 = 0;
    // The file of `kept` and its length (of two entries of that path, the last counts).
    let mut contents: Option<(std::fs::File, u64)> = None;
    // Entries are inflated through it: a buffer used again stays in the processor's cache.
    let mut buffer = vec![0u8; 1 << 20];
    for index in 0..zip.len() {
        let mut entry =
            zip.by_index(index).map_err(|e| archive_error(archive, format!("unreadable entry #{index} ({e})")))?;
        let name = entry
            .name()
            .map_err(|e| archive_error(archive, format!("entry #{index} has an unreadable name ({e})")))?
            .to_string();
        let relative = safe_relative_path(&name)
            .ok_or_else(|| archive_error(archive, format!("refusing entry '{name}': it leaves the FMU folder")))?;
        if entry.is_symlink() {
            return Err(archive_error(archive, format!("refusing entry '{name}': links are not allowed")));
        }
        let target = dir.path().join(&relative);
        if entry.is_dir() {
            std::fs::create_dir_all(&target).map_err(|e| Error::io(&target, "cannot create folder", e))?;
            continue;
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, "cannot create folder", e))?;
        }
        let is_kept = relative == kept && !kept.as_os_str().is_empty();
        // The kept file is read back, through its mapping.
        let mut out = std::fs::OpenOptions::new()
            .read(is_kept)
            .write(true)
            .create(true)
            .truncate(true)
            .open(&target)
            .map_err(|e| Error::io(&target, "cannot create", e))?;
        // Read one byte past the remaining budget to notice an oversized entry without trusting
        // the size the archive claims.
        let remaining = size_limit.saturating_sub(total);
        let mut limited = (&mut entry).take(remaining + 1);
        let written = copy(&mut limited, &mut out, &mut buffer)
            .map_err(|e| archive_error(archive, format!("cannot unpack '{name}' ({e})")))?;
        total += written;
        if total > size_limit {
            return Err(archive_error(archive, format!("unpacked size exceeds the limit of {size_limit} bytes")));
        }
        if is_kept {
            contents = Some((out, written));
        }
    }
    let read = match contents {
        None => read(None),
        Some((file, len)) => {
            let target = dir.path().join(kept);
            let mapped = MappedFile::new(&file, len as usize).map_err(|e| Error::io(&target, "cannot read", e))?;
            read(Some(mapped.bytes()))
        }
    };
    Ok((dir, read))
}

/// Copies all of `source` to `file` through `buffer`, written a full buffer at a time (the
/// inflater hands out a few kilobytes per read); the bytes copied.
fn copy(source: &mut impl Read, file: &mut std::fs::File, buffer: &mut [u8]) -> std::io::Result<u64> {
    let mut total = 0;
    loop {
        let mut n = 0;
        while n < buffer.len() {
            match source.read(&mut buffer[n..]) {
                Ok(0) => break,
                Ok(k) => n += k,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => return Err(e),
            }
        }
        file.write_all(&buffer[..n])?;
        total += n as u64;
        if n < buffer.len() {
            return Ok(total);
        }
    }
}

/// The contents of the file `wanted` (a relative path) of `archive`, read without unpacking
/// anything (for a tool that only shows it), refused above `size_limit` bytes; `None` if the
/// archive has no such file. Of two entries of that path, the last counts, as when unpacking.
pub fn read_entry(archive: &Path, wanted: &Path, size_limit: u64) -> Result<Option<Vec<u8>>> {
    let file = std::fs::File::open(archive).map_err(|e| Error::io(archive, "cannot open FMU", e))?;
    let mut zip =
        zip::ZipArchive::new(file).map_err(|e| archive_error(archive, format!("not a valid zip archive ({e})")))?;
    let is_wanted = |name: &str| safe_relative_path(name).is_some_and(|p| p == wanted);
    let found =
        (0..zip.len()).rev().find(|&i| zip.name_for_index(i).and_then(|n| n.ok()).is_some_and(|n| is_wanted(&n)));
    let Some(index) = found else { return Ok(None) };
    let mut entry =
        zip.by_index(index).map_err(|e| archive_error(archive, format!("unreadable entry #{index} ({e})")))?;
    if entry.is_dir() || entry.is_symlink() {
        return Ok(None);
    }
    let mut bytes = Vec::with_capacity(entry.size().min(size_limit + 1).min(1 << 28) as usize);
    super::huge_pages::advise(&bytes);
    (&mut entry)
        .take(size_limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| archive_error(archive, format!("cannot read '{}' ({e})", wanted.display())))?;
    if bytes.len() as u64 > size_limit {
        return Err(archive_error(archive, format!("unpacked size exceeds the limit of {size_limit} bytes")));
    }
    Ok(Some(bytes))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn relative_paths_pass_and_escaping_ones_are_refused() {
        assert_eq!(safe_relative_path("binaries/linux64/a.so"), Some(PathBuf::from("binaries/linux64/a.so")));
        assert_eq!(safe_relative_path("./modelDescription.xml"), Some(PathBuf::from("modelDescription.xml")));
        assert_eq!(safe_relative_path("../evil"), None);
        assert_eq!(safe_relative_path("a/../../evil"), None);
        assert_eq!(safe_relative_path("/etc/passwd"), None);
    }
}
