/*---------------------------------------------------------------------------*\
    pipeCfdDem -- License: GPL-3.0-or-later

Class
    Foam::pipeCfdDem::uniformGrid

Description
    A box cut into cubic bins of one size, indexed x fastest: the flat DEM
    loop's linked-cell grid for the Verlet lists and its bins of mesh wall
    faces (PipeCloud).  A point outside the box belongs to the nearest bin.
\*---------------------------------------------------------------------------*/

#ifndef pipeCfdDem_uniformGrid_H
#define pipeCfdDem_uniformGrid_H

#include "boundBox.H"
#include "Vector.H"

namespace Foam
{
namespace pipeCfdDem
{

class uniformGrid
{
    point origin_ = Zero;
    scalar size_ = 1;
    Vector<label> n_ = Vector<label>(1, 1, 1);

public:

    uniformGrid() = default;

    //- Bins of `size` (at least SMALL) covering `box`
    uniformGrid(const boundBox& box, const scalar size)
    :
        origin_(box.min()),
        size_(max(size, SMALL))
    {
        for (direction c = 0; c < 3; ++c)
        {
            n_[c] = max(label((box.max()[c] - box.min()[c])/size_) + 1, 1);
        }
    }

    //- Bins along each axis
    const Vector<label>& n() const
    {
        return n_;
    }

    label size() const
    {
        return n_.x()*n_.y()*n_.z();
    }

    //- The bin holding x along each axis (clamped to the grid)
    Vector<label> binOf(const point& x) const
    {
        Vector<label> ijk;
        for (direction c = 0; c < 3; ++c)
        {
            ijk[c] = min(max(label((x[c] - origin_[c])/size_), label(0)), n_[c] - 1);
        }
        return ijk;
    }

    label index(const label ix, const label iy, const label iz) const
    {
        return (iz*n_.y() + iy)*n_.x() + ix;
    }

    label index(const Vector<label>& ijk) const
    {
        return index(ijk.x(), ijk.y(), ijk.z());
    }
};

} // End namespace pipeCfdDem
} // End namespace Foam

#endif
