# Shared scene of the cost benchmark (bench/cost): every deck includes this
# file first, so the numbers that make the comparison fair live in one place.
# Decks are run with bench/cost as working directory (run.sh does that).
#
# Command-line -var settings win over the index defaults below.
variable        pot index ../../potentials   # material files (compare.sh: the old commit's for its runs)

variable        N      index 30     # particles per side (N^3 particles)
variable        steps  index 200    # timed steps
variable        count  index 0      # 1: after the (0-step) run, count partners

# copper, SI units
variable        l0     equal 5.0e-4                 # lattice spacing [m]
variable        E      equal 124e9                  # Young's modulus [Pa]
variable        nu     equal 0.34
variable        rho    equal 8960                   # [kg/m^3]
variable        K      equal ${E}/(3*(1-2*${nu}))   # bulk modulus
variable        G      equal ${E}/(2*(1+${nu}))     # shear modulus
variable        vol    equal ${l0}^3                # particle volume
variable        mass   equal ${rho}*${vol}          # particle mass

# 3.0001 l0 holds the 122 lattice neighbours with |n|^2 <= 9 and none
# further out; the .0001 keeps the r = 3 l0 shell clear of round-off.
variable        rc     equal 3.0001*${l0}           # range / horizon / kernel
variable        skin   equal 0.1*${l0}
variable        dt     equal 2e-8

# lattice points 0..N-1 on each axis; the half-spacing margins keep
# create_atoms clear of points on the region faces
variable        lo     equal -0.5
variable        hi     equal ${N}-0.5

# gentle uniaxial compression: v_z = vtop * z/Lz (strain rate ~67/s, so the
# block stays elastic and no neighbour list rebuild is triggered in 200 steps)
variable        vtop   equal -1.0
variable        Lz     equal ${N}*${l0}
