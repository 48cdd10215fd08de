//! A compact CSR matrix (u32 columns) with the two kernels the multigrid set-up needs: transpose
//! and sparse product (Gustavson 1978, one dense marker per task), and the row product both the
//! cycle and the PCG use (`sparse_dot`). The generic `sprs` products allocate per row and cost
//! as much as a whole PCG solve on the PPE; these run row blocks in parallel, each block in a
//! fixed order, so results are deterministic whatever the thread count.

use super::team::Gather;
use rayon::prelude::*;
use sprs::CsMat;

/// Rows of one parallel task.
pub(crate) const BLOCK: usize = 512;
/// Below this many stored entries everything runs on the calling thread: a rayon fork costs
/// more than the arithmetic of a smaller product.
pub(crate) const PARALLEL_MIN_NNZ: usize = 150_000;

/// A stored column index.
pub(crate) trait ColumnIndex: Copy {
    fn index(self) -> usize;
}

impl ColumnIndex for u32 {
    #[inline]
    fn index(self) -> usize {
        self as usize
    }
}

impl ColumnIndex for usize {
    #[inline]
    fn index(self) -> usize {
        self
    }
}

/// sum_k v_k x[c_k] in four interleaved partial sums. One running sum is a chain of dependent
/// additions (4 cycles each); four let the core overlap them. The order of the sums is fixed,
/// so results are deterministic.
#[inline]
pub(crate) fn sparse_dot<I, T, X>(c: &[I], v: &[T], x: &X) -> T
where
    I: ColumnIndex,
    T: Copy + Default + std::ops::Add<Output = T> + std::ops::Mul<Output = T>,
    X: Gather<T> + ?Sized,
{
    let mut acc = [T::default(); 4];
    let whole = c.len() & !3;
    for (c4, v4) in c[..whole].chunks_exact(4).zip(v[..whole].chunks_exact(4)) {
        for k in 0..4 {
            acc[k] = acc[k] + v4[k] * x.at(c4[k].index());
        }
    }
    for (k, (&j, &a)) in c[whole..].iter().zip(&v[whole..]).enumerate() {
        acc[k] = acc[k] + a * x.at(j.index());
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

#[derive(Clone, Debug, Default)]
pub struct Csr {
    pub rows: usize,
    pub cols: usize,
    pub ptr: Vec<usize>,
    pub col: Vec<u32>,
    pub val: Vec<f64>,
}

/// Rows of one block: their lengths, columns and values.
type Block = (Vec<usize>, Vec<u32>, Vec<f64>);

impl Csr {
    pub fn from_sprs(a: &CsMat<f64>) -> Self {
        assert!(a.is_csr() && a.cols() < u32::MAX as usize);
        Self {
            rows: a.rows(),
            cols: a.cols(),
            ptr: a.indptr().raw_storage().to_vec(),
            col: a.indices().iter().map(|&c| c as u32).collect(),
            val: a.data().to_vec(),
        }
    }

    pub fn nnz(&self) -> usize {
        self.val.len()
    }

    #[inline]
    pub fn row(&self, i: usize) -> (&[u32], &[f64]) {
        let (s, e) = (self.ptr[i], self.ptr[i + 1]);
        (&self.col[s..e], &self.val[s..e])
    }

    /// Diagonal entries (1 where a row has none, which the PPE never produces).
    pub fn diagonal(&self) -> Vec<f64> {
        (0..self.rows)
            .map(|i| {
                let (c, v) = self.row(i);
                c.iter()
                    .position(|&j| j as usize == i)
                    .map_or(1.0, |k| v[k])
            })
            .collect()
    }

    /// A^T, rows in ascending column order.
    pub fn transpose(&self) -> Csr {
        let mut ptr = vec![0usize; self.cols + 1];
        for &c in &self.col {
            ptr[c as usize + 1] += 1;
        }
        for c in 0..self.cols {
            ptr[c + 1] += ptr[c];
        }
        let mut fill = ptr.clone();
        let mut col = vec![0u32; self.nnz()];
        let mut val = vec![0.0; self.nnz()];
        for i in 0..self.rows {
            let (c, v) = self.row(i);
            for (&j, &a) in c.iter().zip(v) {
                let k = fill[j as usize];
                col[k] = i as u32;
                val[k] = a;
                fill[j as usize] += 1;
            }
        }
        Csr {
            rows: self.cols,
            cols: self.rows,
            ptr,
            col,
            val,
        }
    }

    /// A B by rows (Gustavson): each output row accumulates scaled rows of B through a dense
    /// marker; columns stay in first-touch order, which the cycle does not mind.
    pub fn mul(&self, b: &Csr) -> Csr {
        assert_eq!(self.cols, b.rows);
        let block = |blk: usize| -> Block {
            let range = blk * BLOCK..((blk + 1) * BLOCK).min(self.rows);
            let mut marker = vec![usize::MAX; b.cols];
            let mut lens = Vec::with_capacity(range.len());
            let mut col = Vec::with_capacity(range.len() * 16);
            let mut val = Vec::with_capacity(range.len() * 16);
            for i in range {
                let start = col.len();
                let (ac, av) = self.row(i);
                for (&k, &a_ik) in ac.iter().zip(av) {
                    let (bc, bv) = b.row(k as usize);
                    for (&j, &b_kj) in bc.iter().zip(bv) {
                        let m = marker[j as usize];
                        if m == usize::MAX || m < start {
                            marker[j as usize] = col.len();
                            col.push(j);
                            val.push(a_ik * b_kj);
                        } else {
                            val[m] += a_ik * b_kj;
                        }
                    }
                }
                lens.push(col.len() - start);
            }
            (lens, col, val)
        };
        let n_blocks = self.rows.div_ceil(BLOCK);
        let blocks: Vec<Block> = if self.nnz() + b.nnz() < PARALLEL_MIN_NNZ {
            (0..n_blocks).map(block).collect()
        } else {
            (0..n_blocks).into_par_iter().map(block).collect()
        };
        let nnz = blocks.iter().map(|b| b.1.len()).sum();
        let mut out = Csr {
            rows: self.rows,
            cols: b.cols,
            ptr: Vec::with_capacity(self.rows + 1),
            col: Vec::with_capacity(nnz),
            val: Vec::with_capacity(nnz),
        };
        out.ptr.push(0);
        for (lens, col, val) in blocks {
            for l in lens {
                let last = out.ptr[out.ptr.len() - 1];
                out.ptr.push(last + l);
            }
            out.col.extend_from_slice(&col);
            out.val.extend_from_slice(&val);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use sprs::TriMat;

    fn random_sparse(rows: usize, cols: usize, seed: u64) -> CsMat<f64> {
        let mut s = seed;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            s >> 33
        };
        let mut t = TriMat::new((rows, cols));
        for i in 0..rows {
            for _ in 0..5 {
                let j = (next() as usize) % cols;
                t.add_triplet(i, j, (next() % 1000) as f64 / 100.0 - 5.0);
            }
        }
        t.to_csr()
    }

    fn dense(a: &Csr) -> Vec<Vec<f64>> {
        let mut d = vec![vec![0.0; a.cols]; a.rows];
        for (i, row) in d.iter_mut().enumerate() {
            let (c, v) = a.row(i);
            for (&j, &x) in c.iter().zip(v) {
                row[j as usize] += x;
            }
        }
        d
    }

    #[test]
    fn product_and_transpose_match_dense_arithmetic() {
        // Several row blocks (on the serial path: below PARALLEL_MIN_NNZ; the parallel one maps
        // the same block function over the blocks).
        let a = Csr::from_sprs(&random_sparse(1500, 900, 1));
        let b = Csr::from_sprs(&random_sparse(900, 700, 2));
        let (da, db) = (dense(&a), dense(&b));
        let c = dense(&a.mul(&b));
        for i in (0..1500).step_by(37) {
            for j in 0..700 {
                let want: f64 = (0..900).map(|k| da[i][k] * db[k][j]).sum();
                assert!(
                    (c[i][j] - want).abs() < 1e-9,
                    "({i},{j}) {} vs {want}",
                    c[i][j]
                );
            }
        }
        let t = dense(&a.transpose());
        for i in 0..1500 {
            for j in 0..900 {
                assert_eq!(t[j][i], da[i][j]);
            }
        }
    }
}
