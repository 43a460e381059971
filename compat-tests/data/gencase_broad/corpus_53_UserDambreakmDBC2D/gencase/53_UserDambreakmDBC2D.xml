<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:37:05">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Politropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <hdp value="1.7" comment="Alternative option to calculate the smoothing length (h=hdp*dp)" />
            <cflnumber value="0.3" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="240" fluidcount="9" />
        <geometry>
            <definition dp="0.004" units_comment="metres (m)">
                <pointmin x="-1" y="0" z="-1" />
                <pointmax x="2.5" y="0" z="2" />
            </definition>
            <commands>
                <list name="GeometryForNormals">
                    <setactive drawpoints="0" drawshapes="1" />
                    <setshapemode>actual | bound</setshapemode>
                    <setmkbound mk="0" />
                    <drawextrude closed="true">
                        <point x="0.002" y="-0.1" z="0.998" />
                        <point x="0.002" y="-0.1" z="0.002" />
                        <point x="1.608" y="-0.1" z="0.002" />
                        <point x="1.608" y="-0.1" z="0.998" />
                        <extrude x="0" y="0.2" z="0" />
                    </drawextrude>
                    <shapeout file="hdp" />
                    <resetdraw />
                </list>
                <mainlist>
                    <!-- Actual geometry at dp/2 -->
                    <runlist name="GeometryForNormals" />
                    <!-- Boundary particles -->
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawextrude closed="true">
                        <point x="0" y="0" z="1" />
                        <point x="0" y="0" z="0" />
                        <!-- <point x="0.85" y="0" z="0" />
                        <point x="1.1" y="0" z="0.25" />
                        <point x="1.35" y="0" z="0" /> -->
                        <point x="1.61" y="0" z="0" />
                        <point x="1.61" y="0" z="1" />
                        <extrude x="0" y="0.1" z="0" />
                        <layers vdp="0,-0.5,-1,-1.5,-2,-2.5,-3" />
                    </drawextrude>
                    <!-- Fluid particles -->
                    <setmkfluid mk="0" />
                    <fillbox x="0.1" y="0" z="0.1">
                        <modefill>void</modefill>
                        <point x="-0.1" y="-1" z="-0.1" />
                        <size x="0.7" y="2" z="0.7" />
                    </fillbox>
                </mainlist>
            </commands>
        </geometry>
        <normals>
            <distanceh value="2.0" comment="Maximum distance (H*distanceh) to compute normals data (default=2)" />
            <geometryfile file="[CaseName]_hdp_Actual.vtk" comment="File with boundary geometry (VTK format)" />
        </normals>
    </casedef>
    <execution>
        <parameters>
            <parameter key="DivClean" value="2" comment="Velocity-divergence error clean 0:None, 1:VEM, 2:VEM+HPDC (default=0)" />
            <parameter key="VEMThreshold" value="0.1" comment="Max VEM acceleration proportion" />
            <parameter key="VolConserve" value="0" comment="Volume Conservation Shifting 0:None, 1:VCS (default=0)" />
            <parameter key="LimiterCoef" value="15.0" comment="Riemann dissipation term limiter coefficient (default=15.0)" />
            <parameter key="SavePosDouble" value="1" comment="Saves particle position using double precision (default=0)" />
            <parameter key="Boundary" value="2" comment="Boundary method 1:DBC, 2:mDBC (default=1)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="3" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="1.5" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="1.2" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** Allowed %/100 of fluid particles out the domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="27473" nb="5272" nbf="5272" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.012" y="0" z="-0.012" />
                    <posmax x="1.624" y="0" z="1.012" />
                </positions>
                <fixed count="5272" id="0-5271" mkcount="1" mkvalues="10" />
                <fluid count="22201" id="5272-27472" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="5272" />
            <fluid mkfluid="0" mk="1" begin="5272" count="22201" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.3" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.004" units_comment="metres (m)" />
            <h value="0.0068" units_comment="metres (m)" />
            <b value="331858.28571" units_comment="Pascal (Pa)" />
            <massbound value="0.016" units_comment="kg" />
            <massfluid value="0.016" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="53_UserDambreakmDBC2D_hdp_Actual.vtk" mk="10" mkbound="0" />
        </vtkout>
    </execution>
</case>
