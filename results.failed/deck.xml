<ParameterList name="fracsim">
  <ParameterList id="16" name="Geometry">
    <Parameter docString="" id="0" isDefault="false" isUsed="true" name="Type" type="string" value="Regular"/>
    <Parameter docString="" id="1" isDefault="false" isUsed="true" name="Notches" type="Array(double)" value="{8.99999999999999932e-03, 0.00000000000000000e+00, 1.09999999999999994e-02, 1.00000000000000002e-02}"/>
    <ParameterList id="5" name="Regular">
      <Parameter docString="" id="2" isDefault="false" isUsed="true" name="Domain" type="Array(double)" value="{0.00000000000000000e+00, 0.00000000000000000e+00, 2.00000000000000004e-02, 1.00000000000000002e-02}"/>
      <Parameter docString="" id="3" isDefault="false" isUsed="true" name="Spacing" type="double" value="1.00000000000000002e-02"/>
      <Parameter docString="Square: nodes at the centres of s x s squares tiling the domain; Triangular: rows s sqrt(3)/2 apart, alternate rows shifted by s/2" id="4" isDefault="true" isUsed="true" name="Pattern" type="string" value="Square"/>
    </ParameterList>
    <Parameter docString="Out-of-plane thickness t of the plane model [m]" id="6" isDefault="true" isUsed="true" name="Thickness" type="double" value="1.00000000000000006e-01"/>
    <ParameterList id="9" name="File">
      <Parameter docString="CSV with header id,x,y,mass,inertia [m, kg, kg m^2], relative to the deck's folder" id="7" isDefault="true" isUsed="true" name="Nodes" type="string" value="nodes.csv"/>
      <Parameter docString="CSV with header i,j,width[,eps_cr,psi_cr] (width = facet length h [m]), relative to the deck's folder" id="8" isDefault="true" isUsed="true" name="Links" type="string" value="links.csv"/>
    </ParameterList>
    <ParameterList id="15" name="Voronoi">
      <Parameter docString="Rectangle {xmin, ymin, xmax, ymax} the cells tile [m]" id="10" isDefault="true" isUsed="true" name="Domain" type="Array(double)" value="{0.00000000000000000e+00, 0.00000000000000000e+00, 1.00000000000000006e-01, 1.00000000000000006e-01}"/>
      <Parameter docString="Mean nucleus spacing s: the domain holds round(area / s^2) cells [m]" id="11" isDefault="true" isUsed="true" name="Cell Size" type="double" value="2.00000000000000004e-03"/>
      <Parameter docString="No two nuclei closer than this times Cell Size (random sequential addition)" id="12" isDefault="true" isUsed="true" name="Minimum Distance Factor" type="double" value="5.00000000000000000e-01"/>
      <Parameter docString="Seed of the nuclei's random generator (mt19937_64)" id="13" isDefault="true" isUsed="true" name="Seed" type="int" value="1"/>
      <Parameter docString="Moves of the nuclei to their cell centroids, for more regular cells" id="14" isDefault="true" isUsed="true" name="Lloyd Iterations" type="int" value="0"/>
    </ParameterList>
  </ParameterList>
  <ParameterList id="24" name="Fracture">
    <Parameter docString="" id="17" isDefault="false" isUsed="true" name="Enabled" type="bool" value="false"/>
    <Parameter docString="Mean of the tensile strain threshold eps_cr [-]" id="18" isDefault="true" isUsed="true" name="Critical Strain Mean" type="double" value="1.00000000000000005e-04"/>
    <Parameter docString="Standard deviation of eps_cr (Gaussian truncated to positive values) [-]" id="19" isDefault="true" isUsed="true" name="Critical Strain Std Dev" type="double" value="2.00000000000000016e-05"/>
    <Parameter docString="Mean of the relative rotation threshold psi_cr [rad]" id="20" isDefault="true" isUsed="true" name="Critical Rotation Mean" type="double" value="1.00000000000000002e-03"/>
    <Parameter docString="Standard deviation of psi_cr (Gaussian truncated to positive values) [rad]" id="21" isDefault="true" isUsed="true" name="Critical Rotation Std Dev" type="double" value="2.00000000000000010e-04"/>
    <Parameter docString="Seed of the thresholds; each link draws from (seed, link id), whatever the ranks" id="22" isDefault="true" isUsed="true" name="Seed" type="int" value="1"/>
    <Parameter docString="Implicit and static schemes: the most critical links broken (at most this many) before the step is solved again, until no intact link violates the criterion" id="23" isDefault="true" isUsed="true" name="Maximum Breaks Per Solve" type="int" value="1"/>
  </ParameterList>
  <ParameterList id="28" name="Contact">
    <Parameter docString="" id="25" isDefault="false" isUsed="true" name="Penalty Stiffness" type="double" value="1.00000000000000000e+13"/>
    <Parameter docString="Whether unlinked cells that overlap repel each other" id="26" isDefault="true" isUsed="true" name="Enabled" type="bool" value="true"/>
    <Parameter docString="Coulomb friction coefficient mu [-]" id="27" isDefault="true" isUsed="true" name="Friction Coefficient" type="double" value="0.00000000000000000e+00"/>
  </ParameterList>
  <ParameterList id="35" name="Initial Conditions">
    <ParameterList id="31" name="left">
      <Parameter docString="" id="29" isDefault="false" isUsed="true" name="Node IDs" type="Array(int)" value="{0}"/>
      <Parameter docString="" id="30" isDefault="false" isUsed="true" name="Velocity" type="Array(double)" value="{1.00000000000000000e+00, 0.00000000000000000e+00, 0.00000000000000000e+00}"/>
    </ParameterList>
    <ParameterList id="34" name="right">
      <Parameter docString="" id="32" isDefault="false" isUsed="true" name="Node IDs" type="Array(int)" value="{1}"/>
      <Parameter docString="" id="33" isDefault="false" isUsed="true" name="Velocity" type="Array(double)" value="{-1.00000000000000000e+00, 0.00000000000000000e+00, 0.00000000000000000e+00}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList id="61" name="Time Integrator">
    <Parameter docString="" id="36" isDefault="false" isUsed="true" name="Type" type="string" value="Central Difference"/>
    <Parameter docString="" id="37" isDefault="false" isUsed="true" name="Time Step" type="double" value="3.99999999999999982e-06"/>
    <Parameter docString="" id="38" isDefault="false" isUsed="true" name="Final Time" type="double" value="1.00000000000000005e-04"/>
    <Parameter docString="a0 of the damping C = a0 M + a1 K0 [1/s]" id="39" isDefault="true" isUsed="true" name="Rayleigh Mass Coefficient" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="a1 of the damping C = a0 M + a1 K0 [s]" id="40" isDefault="true" isUsed="true" name="Rayleigh Stiffness Coefficient" type="double" value="0.00000000000000000e+00"/>
    <Parameter docString="Implicit schemes: how many times a step whose Newton solve does not converge is halved (into 2, 4, ... sub-steps; 4: down to dt/16) before the run stops" id="41" isDefault="true" isUsed="true" name="Maximum Step Cuts" type="int" value="4"/>
    <Parameter docString="Newton converges when ||r|| &lt;= this * ||r0|| (two-norm of the residual)" id="42" isDefault="true" isUsed="true" name="Nonlinear Relative Tolerance" type="double" value="1.00000000000000004e-10"/>
    <Parameter docString="... or when ||r|| &lt;= this [N]" id="43" isDefault="true" isUsed="true" name="Nonlinear Absolute Tolerance" type="double" value="1.00000000000000002e-08"/>
    <Parameter docString="... or when ||dx|| &lt;= this * ||x|| (two-norms over all dofs)" id="44" isDefault="true" isUsed="true" name="Nonlinear Update Tolerance" type="double" value="1.00000000000000004e-10"/>
    <Parameter docString="Newton iterations before a step is declared failed" id="45" isDefault="true" isUsed="true" name="Maximum Nonlinear Iterations" type="int" value="25"/>
    <ParameterList id="47" name="Central Difference">
      <Parameter docString="When > 0, the step is this fraction of the critical step 2 / omega_max (omega_max bounded from above by Gershgorin on M^-1/2 K0 M^-1/2) and Time Step is ignored; 0 uses Time Step, which must not exceed the critical step" id="46" isDefault="true" isUsed="true" name="Time Step Fraction" type="double" value="0.00000000000000000e+00"/>
    </ParameterList>
    <ParameterList id="51" name="Energy Decaying">
      <Parameter docString="Dissipation of the stress (or force) average [-]" id="48" isDefault="true" isUsed="true" name="alpha1" type="double" value="5.00000000000000028e-02"/>
      <Parameter docString="Dissipation of the displacement update [-]" id="49" isDefault="true" isUsed="true" name="alpha2" type="double" value="5.00000000000000028e-02"/>
      <Parameter docString="Stress Averaged: energy decays for nonlinear beams; Force Averaged: the paper's literal variant, for comparison" id="50" isDefault="true" isUsed="true" name="Internal Force" type="string" value="Stress Averaged"/>
    </ParameterList>
    <ParameterList id="53" name="HHT-alpha">
      <Parameter docString="HHT alpha; beta = (1 - alpha)^2 / 4 and gamma = 1/2 - alpha follow [-]" id="52" isDefault="true" isUsed="true" name="alpha" type="double" value="-1.00000000000000006e-01"/>
    </ParameterList>
    <ParameterList id="56" name="Newmark">
      <Parameter docString="Newmark beta (1/4: trapezoidal rule) [-]" id="54" isDefault="true" isUsed="true" name="beta" type="double" value="2.50000000000000000e-01"/>
      <Parameter docString="Newmark gamma (1/2: no numerical damping) [-]" id="55" isDefault="true" isUsed="true" name="gamma" type="double" value="5.00000000000000000e-01"/>
    </ParameterList>
    <ParameterList id="58" name="Static">
      <Parameter docString="Increments from t = 0 to Final Time; loads and prescribed displacements are evaluated at these pseudo-times, and every step is written" id="57" isDefault="true" isUsed="true" name="Load Steps" type="int" value="10"/>
    </ParameterList>
    <ParameterList id="59" name="Nonlinear Solver"/>
    <ParameterList id="60" name="Linear Solver"/>
  </ParameterList>
  <ParameterList id="71" name="Output">
    <Parameter docString="" id="62" isDefault="false" isUsed="true" name="Directory" type="string" value="results"/>
    <Parameter docString="" id="63" isDefault="false" isUsed="true" name="Interval" type="int" value="1"/>
    <Parameter docString="" id="64" isDefault="false" isUsed="true" name="Tracked Nodes" type="Array(int)" value="{0, 1}"/>
    <Parameter docString="Steps between two tracked.csv rows in dynamic runs (0: the Interval); a small one samples the tracked nodes finely without the cost of field outputs" id="65" isDefault="true" isUsed="true" name="Tracked Interval" type="int" value="0"/>
    <Parameter docString="Steps between two checkpoints (checkpoint.h5 in the results folder, the whole state, for fracsim --restart); 0: only when SIGINT or SIGTERM stops the run. Every dynamic scheme (not Static)" id="66" isDefault="true" isUsed="true" name="Checkpoint Interval" type="int" value="0"/>
    <Parameter docString="Points {x0, y0, x1, y1, ...}: the node nearest to each (its reference nucleus) is tracked as well, after the Tracked Nodes [m]" id="67" isDefault="true" isUsed="true" name="Tracked Points" type="Array(double)" value="{}"/>
    <Parameter docString="Times of the crack-pattern pictures cracks_&lt;time in microseconds>us.png, drawn at the first output step at or after each [s]" id="68" isDefault="true" isUsed="true" name="Snapshot Times" type="Array(double)" value="{}"/>
    <Parameter docString="How many times larger the pictures draw displacements and rotations" id="69" isDefault="true" isUsed="true" name="Picture Magnification" type="double" value="1.00000000000000000e+00"/>
    <ParameterList id="70" name="Force Displacement"/>
  </ParameterList>
  <ParameterList id="76" name="Material">
    <Parameter docString="Young's modulus E of the links [Pa]" id="72" isDefault="true" isUsed="true" name="Young's Modulus" type="double" value="3.00000000000000000e+10"/>
    <Parameter docString="Shear modulus G of the links [Pa]" id="73" isDefault="true" isUsed="true" name="Shear Modulus" type="double" value="1.25000000000000000e+10"/>
    <Parameter docString="Mass density rho of the cells [kg/m^3]" id="74" isDefault="true" isUsed="true" name="Density" type="double" value="2.40000000000000000e+03"/>
    <Parameter docString="Shear correction kappa: shear area A_s = kappa h t [-]" id="75" isDefault="true" isUsed="true" name="Shear Correction" type="double" value="1.00000000000000000e+00"/>
  </ParameterList>
  <ParameterList id="77" name="Boundary Conditions"/>
  <ParameterList id="78" name="Loads"/>
  <Validators/>
</ParameterList>

