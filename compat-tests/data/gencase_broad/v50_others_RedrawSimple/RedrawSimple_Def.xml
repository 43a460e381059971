<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase4 v4.0.055 (10-11-2017)" date="10-11-2017 18:48:07">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <cflnumber value="0.2" comment="Coefficient to multiply Dt" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="30" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.2" comment="Coefficient to calculate the smoothing length (H=coefficient*sqrt(3*dp^2) in 3D)" />
            <gamma value="7" comment="Politropic constant for water used in the state equation" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m3" />
        </constantsdef>
        <mkconfig boundcount="220" fluidcount="8">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.05" units_comment="metres (m)">
                <pointmin x="-1" y="0" z="-1" />
                <pointmax x="36.5" y="0" z="13" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <!-- Creates bottom with holes. -->
                    <setmkbound mk="0" />
                    <drawline>
                        <point x="0" y="0" z="2" />
                        <point x="0" y="0" z="0" />
                    </drawline>
                    <setmkbound mk="1" />
                    <drawline>
                        <point x="0" y="0" z="0" />
                        <point x="1" y="0" z="0" />
                    </drawline>
                    <drawline>
                        <point x="1.1" y="0" z="0" />
                        <point x="3" y="0" z="0.5" />
                    </drawline>
                    <drawline>
                        <point x="3.1" y="0" z="0.5" />
                        <point x="3.5" y="0" z="0.5" />
                    </drawline>
                    <drawline>
                        <point x="3.6" y="0" z="0.6" />
                        <point x="3.75" y="0" z="0.25" />
                    </drawline>
                    <drawlines>
                        <point x="3.75" y="0" z="0.25" />
                        <point x="4.5" y="0" z="0.25" />
                        <point x="6" y="0" z="2" />
                    </drawlines>
                    <cellsout file="test_00" />
                    <!-- Fills the holes. -->
                    <setmkbound mk="2" />
                    <redrawnear times="1" targettp="void" bordertp="bound" bordermk="1" />
                    <cellsout file="test_01" />
                    <!-- Fills fluid area. -->
                    <setmkfluid mk="0" />
                    <fillbox x="0.5" y="0" z="0.5">
                        <modefill>void</modefill>
                        <point x="0" y="-1" z="0" />
                        <size x="6" y="2" z="1.5" />
                    </fillbox>
                    <cellsout file="test_02" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <parameters>
            <parameter key="PosDouble" value="0" comment="Precision in particle interaction 0:Simple, 1:Double, 2:Uses and saves double (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" units_comment="m2/s" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="1" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
			<parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="1.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtemin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="1" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="Allowed %/100 of fluid particles out the domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimun and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default" />
            </simulationdomain>
        </parameters>
        <particles np="2816" nb="552" nbf="552" mkboundfirst="9" mkfluidfirst="1">
            <_summary>
                <fixed count="552" id="0-551" mkcount="3" mkvalues="9-11" />
                <fluid count="2264" id="552-2815" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="9" begin="0" count="40" />
            <fixed mkbound="1" mk="10" begin="40" count="157" />
            <fixed mkbound="2" mk="11" begin="197" count="355" />
            <fluid mkfluid="0" mk="1" begin="552" count="2264" />
        </particles>
        <constants>
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.05" units_comment="metres (m)" />
            <h value="8.4852813742E-002" units_comment="metres (m)" />
            <b value="1.7027357143E+006" units_comment="Pascal (Pa)" />
            <massbound value="2.5000000000E+000" units_comment="kg" />
            <massfluid value="2.5000000000E+000" units_comment="kg" />
        </constants>
        <motion />
    </execution>
</case>
