<?xml version="1.0" encoding="UTF-8" standalone="no" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:34:49">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="40" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="0.8" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.25" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="2" fluidcount="2" />
        <geometry>
            <definition dp="0.02" units_comment="metres (m)">
                <pointmin x="-1.0" y="-1.0" z="-1.0" />
                <pointmax x="1.0" y="1.0" z="1.0" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkfluid mk="0" name="FluidLeft" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-0.482" y="-0.482" z="-0.482" />
                        <size x="0.3213" y="0.964" z="0.3213" />
                    </drawbox>
                    <setmkfluid mk="1" name="FluidRight" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.1607" y="-0.482" z="-0.482" />
                        <size x="0.3213" y="0.964" z="0.3213" />
                    </drawbox>
                    <setmkbound mk="0" name="Container" />
                    <drawbox>
                        <boxfill>all</boxfill>
                        <point x="-0.5" y="-0.5" z="-0.5" />
                        <size x="1.0" y="1.0" z="1.0" />
                    </drawbox>
                    <shapeout file="Container" />
                    <setmkbound mk="1" name="MiddleSphere" />
                    <drawsphere radius="0.1">
                        <point x="0.0" y="0.0" z="0.0" />
                    </drawsphere>
                    <shapeout file="MiddleSphere" />
                </mainlist>
            </commands>
        </geometry>
    </casedef>
    <execution>
        <special>
            <accinputs>
                <accinput mkfluid="0">
                    <acccentre x="0" y="0" z="0" comment="Center of acceleration" units_comment="metres (m)" />
                    <globalgravity value="1" comment="Global gravity enabled (1) or disabled (0)" />
                    <acctimesfile value="CaseForcesData_0.csv" comment="File with linear and angular acceleration data" />
                </accinput>
                <accinput mkfluid="1">
                    <acccentre x="0" y="0" z="0" comment="Center of acceleration" units_comment="metres (m)" />
                    <globalgravity value="1" comment="Global gravity enabled (1) or disabled (0)" />
                    <acctimesfile value="CaseForcesData_1.csv" comment="File with linear and angular acceleration data" />
                </accinput>
            </accinputs>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.1" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="1" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="5" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.02" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 20%" />
            </simulationdomain>
        </parameters>
        <particles np="44063" nb="15741" nbf="15741" mkboundfirst="3" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.5" y="-0.5" z="-0.5" />
                    <posmax x="0.5" y="0.5" z="0.5" />
                </positions>
                <fixed count="15741" id="0-15740" mkcount="2" mkvalues="3-4" />
                <fluid count="28322" id="15741-44062" mkcount="2" mkvalues="1-2" />
            </_summary>
            <fixed mkbound="0" mk="3" begin="0" count="15002" />
            <fixed mkbound="1" mk="4" begin="15002" count="739" />
            <fluid mkfluid="0" mk="1" begin="15741" count="14161" />
            <fluid mkfluid="1" mk="2" begin="29902" count="14161" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.25" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.02" units_comment="metres (m)" />
            <h value="0.027712812921" units_comment="metres (m)" />
            <b value="717531.42857" units_comment="Pascal (Pa)" />
            <massbound value="0.008" units_comment="kg" />
            <massfluid value="0.008" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="3" mkfluidfirst="1">
            <vtkfile name="CaseForces_Container_Actual.vtk" mk="3" mkbound="0" />
            <vtkfile name="CaseForces_MiddleSphere_Actual.vtk" mk="4" mkbound="1" />
        </vtkout>
    </execution>
</case>
