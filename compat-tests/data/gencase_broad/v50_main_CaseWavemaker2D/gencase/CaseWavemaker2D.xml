<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:34:54">
    <casedef>
        <constantsdef>
            <!--DEFINITION OF CONSTANTS -->
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.5" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <!--DEFINITION OF DOMAIN WHERE PARTICLES WILL BE CREATED -->
            <definition dp="0.005" units_comment="metres (m)">
                <pointmin x="0.8" y="0.2" z="-0.2" />
                <pointmax x="6.5" y="0.2" z="1" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | real | bound</setshapemode>
                    <setdrawmode mode="solid" />
                    <!--CREATION OF BOUNDARY PARTICLES (WAVEMAKER) -->
                    <setmkbound mk="10" />
                    <drawbox cmt="Piston">
                        <boxfill>solid</boxfill>
                        <point x="1" y="0" z="0" />
                        <size x="0.03" y="0.37" z="0.55" />
                    </drawbox>
                    <!--CREATION OF BOUNDARY PARTICLES (WALLS OF TANK) -->
                    <setmkbound mk="20" />
                    <drawbox>
                        <boxfill>bottom | left | right | front | back</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="10" y="0.37" z="0.55" />
                    </drawbox>
                    <shapeout file="box" reset="true" />
                    <setdrawmode mode="full" />
                    <!--CREATION OF BOUNDARY PARTICLES (STRUCTURE FROM STL) -->
                    <setmkbound mk="50" />
                    <move x="4" y="0.0" z="0.0" />
                    <drawfilestl file="CaseWavemaker2D_Structure.stl" />
                    <matrixreset />
                    <!--CREATION OF FLUID PARTICLES (FILLBOX WITH WATER) -->
                    <setmkfluid mk="0" />
                    <fillbox x="3" y="0.2" z="0.1">
                        <modefill>void</modefill>
                        <point x="0.5" y="0" z="0" />
                        <size x="16" y="0.3" z="0.31" />
                    </fillbox>
                    <setmkfluid mk="0" />
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <!--MOVEMENT OF WAVEMAKER FROM AN EXTERNAL FILE -->
            <objreal ref="10">
                <begin mov="1" start="0.00" finish="100" />
                <mvfile id="1" duration="25">
                    <file name="CaseWavemaker2D_Piston_Movement.dat" fields="3" fieldtime="0" fieldx="1" />
                </mvfile>
            </objreal>
        </motion>
    </casedef>
    <execution>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (def=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Eulerian equations (def=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (def=1)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity Formulation 1:Artificial, 2:Laminar+SPS (def=1)" />
            <parameter key="Visco" value="0.02" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (def=1)" />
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
            <parameter key="TimeMax" value="10" comment="Time of simulation" />
            <parameter key="TimeOut" value="0.05" comment="Time between output files" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <particles np="53087" nb="2354" nbf="1809" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0.8" y="0.2" z="0" />
                    <posmax x="6.495" y="0.2" z="0.545" />
                </positions>
                <fixed count="1809" id="0-1808" mkcount="2" mkvalues="30,60" />
                <moving count="545" id="1809-2353" mkcount="1" mkvalues="20" />
                <fluid count="50733" id="2354-53086" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="20" mk="30" begin="0" count="710" />
            <fixed mkbound="50" mk="60" begin="710" count="1099" />
            <moving mkbound="10" mk="20" begin="1809" count="545" refmotion="0" />
            <fluid mkfluid="0" mk="1" begin="2354" count="50733" />
        </particles>
        <constants>
            <data2d value="true" />
            <data2dposy value="0.2" units_comment="metres (m)" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.005" units_comment="metres (m)" />
            <h value="0.010606601718" units_comment="metres (m)" />
            <b value="168171.42857" units_comment="Pascal (Pa)" />
            <massbound value="0.025" units_comment="kg" />
            <massfluid value="0.025" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" finish="100" />
                <mvrectfile id="1" duration="25">
                    <file name="CaseWavemaker2D_Piston_Movement.dat" fields="3" fieldtime="0" fieldx="1" />
                </mvrectfile>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseWavemaker2D_box_Dp.vtk" mk="20,30" mkbound="10,20" />
            <vtkfile name="CaseWavemaker2D_box_Actual.vtk" mk="20,30" mkbound="10,20" />
            <vtkfile name="CaseWavemaker2D__Dp.vtk" mk="60" mkbound="50" />
            <vtkfile name="CaseWavemaker2D__Actual.vtk" mk="60" mkbound="50" />
        </vtkout>
    </execution>
</case>
