//! Little-endian bytes for saved states: every model writes its state with [`Writer`] and
//! reads it back with [`Reader`], whose every read checks what is left, so that bytes from
//! elsewhere are refused with a reason, never read past their end.

use std::fmt;

/// Why bytes could not be restored.
#[derive(Clone, Debug, PartialEq)]
pub struct StateError(pub String);

impl fmt::Display for StateError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot restore the state: {}", self.0)
    }
}

impl std::error::Error for StateError {}

#[derive(Default)]
pub struct Writer(Vec<u8>);

impl Writer {
    pub fn into_bytes(self) -> Vec<u8> {
        self.0
    }
    pub fn bytes(&mut self, b: &[u8]) {
        self.0.extend_from_slice(b);
    }
    pub fn u8(&mut self, v: u8) {
        self.0.push(v);
    }
    pub fn u32(&mut self, v: u32) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn u64(&mut self, v: u64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    pub fn f64(&mut self, v: f64) {
        self.0.extend_from_slice(&v.to_le_bytes());
    }
    /// A length prefix, then the values.
    pub fn f64s(&mut self, v: &[f64]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|x| self.f64(*x));
    }
    pub fn u32s(&mut self, v: &[u32]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|x| self.u32(*x));
    }
    pub fn usizes(&mut self, v: &[usize]) {
        self.u64(v.len() as u64);
        v.iter().for_each(|x| self.u64(*x as u64));
    }
}

pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    pub fn new(bytes: &'a [u8]) -> Self {
        Self { bytes, at: 0 }
    }

    /// The next `n` bytes.
    pub fn take(&mut self, n: usize) -> Result<&'a [u8], StateError> {
        let end = self.at.checked_add(n).filter(|e| *e <= self.bytes.len());
        let end = end.ok_or_else(|| StateError("truncated data".into()))?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }

    /// The bytes not yet read (consumed).
    pub fn rest(&mut self) -> &'a [u8] {
        let s = &self.bytes[self.at..];
        self.at = self.bytes.len();
        s
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], StateError> {
        let b = self.take(N)?;
        b.try_into()
            .map_err(|_| StateError("truncated data".into()))
    }

    pub fn u8(&mut self) -> Result<u8, StateError> {
        Ok(self.array::<1>()?[0])
    }
    pub fn u32(&mut self) -> Result<u32, StateError> {
        Ok(u32::from_le_bytes(self.array()?))
    }
    pub fn u64(&mut self) -> Result<u64, StateError> {
        Ok(u64::from_le_bytes(self.array()?))
    }
    pub fn f64(&mut self) -> Result<f64, StateError> {
        Ok(f64::from_le_bytes(self.array()?))
    }

    /// A length prefix that must be `expected`.
    pub fn len(&mut self, expected: usize, what: &str) -> Result<usize, StateError> {
        let n = self.u64()? as usize;
        if n != expected {
            return Err(StateError(format!(
                "{what}: {n} entries, this model has {expected}"
            )));
        }
        Ok(n)
    }

    /// A length prefix that must not exceed `max` (guards allocations against bad bytes).
    pub fn len_at_most(&mut self, max: usize, what: &str) -> Result<usize, StateError> {
        let n = self.u64()? as usize;
        if n > max {
            return Err(StateError(format!("{what}: {n} entries, at most {max}")));
        }
        Ok(n)
    }

    /// `expected` values after their length prefix.
    pub fn f64s(&mut self, expected: usize, what: &str) -> Result<Vec<f64>, StateError> {
        let n = self.len(expected, what)?;
        (0..n).map(|_| self.f64()).collect()
    }

    /// A length-prefixed run of 8-byte values, its length bounded by the bytes left.
    pub fn eight_byte_values<T>(
        &mut self,
        what: &str,
        mut read: impl FnMut(&mut Self) -> Result<T, StateError>,
    ) -> Result<Vec<T>, StateError> {
        let left = self.bytes.len() - self.at;
        let count = self.len_at_most(left / 8, what)?;
        (0..count).map(|_| read(self)).collect()
    }

    /// Ok if every byte was read.
    pub fn finish(&self) -> Result<(), StateError> {
        if self.at == self.bytes.len() {
            Ok(())
        } else {
            Err(StateError("trailing bytes".into()))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_round_trip_and_short_or_long_bytes_are_refused() {
        let mut w = Writer::default();
        w.bytes(b"MAGIC");
        w.u8(7);
        w.u32(0xdead_beef);
        w.f64(-1.5);
        w.f64s(&[1.0, 2.0]);
        w.usizes(&[3, 4, 5]);
        let bytes = w.into_bytes();
        let mut r = Reader::new(&bytes);
        assert_eq!(r.take(5).unwrap(), b"MAGIC");
        assert_eq!(r.u8().unwrap(), 7);
        assert_eq!(r.u32().unwrap(), 0xdead_beef);
        assert_eq!(r.f64().unwrap(), -1.5);
        assert!(r.clone_at().f64s(3, "values").is_err(), "a wrong length");
        assert_eq!(r.f64s(2, "values").unwrap(), [1.0, 2.0]);
        let v = r.eight_byte_values("sizes", |r| r.u64()).unwrap();
        assert_eq!(v, [3, 4, 5]);
        r.finish().unwrap();
        assert!(r.u8().is_err(), "nothing is read past the end");
        let mut short = Reader::new(&bytes[..bytes.len() - 1]);
        short.take(5 + 1 + 4 + 8 + 8 + 16).unwrap();
        assert!(short.eight_byte_values("sizes", |r| r.u64()).is_err());
        let mut long = Reader::new(&bytes);
        long.take(5).unwrap();
        assert!(long.finish().is_err());
    }

    impl Reader<'_> {
        fn clone_at(&self) -> Self {
            Reader {
                bytes: self.bytes,
                at: self.at,
            }
        }
    }
}
