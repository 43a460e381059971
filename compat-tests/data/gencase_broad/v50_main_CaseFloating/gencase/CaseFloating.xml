<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:34:48">
    <casedef>
        <constantsdef>
            <lattice bound="2" fluid="1" />
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.0" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.1" units_comment="metres (m)">
                <pointmin x="-1" y="-1" z="-1" />
                <pointmax x="17" y="7" z="6" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>dp | real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="10" />
                    <drawbox cmt="Piston">
                        <boxfill>solid</boxfill>
                        <point x="0.7" y="0" z="0" />
                        <size x="0.3" y="6" z="5" />
                    </drawbox>
                    <setdrawmode mode="face" />
                    <setmkbound mk="20" />
                    <drawbox>
                        <boxfill>bottom | right | front | back</boxfill>
                        <point x="0" y="0" z="0" />
                        <size x="16" y="6" z="6" />
                    </drawbox>
                    <setdrawmode mode="full" />
                    <setmkbound mk="50" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="10" y="2" z="3" />
                        <size x="2" y="2" z="2" />
                    </drawbox>
                    <setmkfluid mk="0" />
                    <fillbox x="5" y="2" z="2">
                        <modefill>void</modefill>
                        <point x="0" y="0" z="0" />
                        <size x="16" y="6" z="4" />
                    </fillbox>
                    <shapeout file="" reset="true" />
                </mainlist>
            </commands>
        </geometry>
        <motion>
            <objreal ref="10">
                <begin mov="1" start="0" finish="100" />
                <mvrectsinu id="1" duration="50">
                    <freq x="0.3" y="0" z="0" />
                    <ampl x="0.5" y="0" z="0" />
                </mvrectsinu>
            </objreal>
        </motion>
        <floatings>
            <floating mkbound="50">
                <massbody value="10000" />
            </floating>
        </floatings>
    </casedef>
    <execution>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="2" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.000001" comment="Viscosity value" units_comment="m^2/s" />
            <parameter key="ViscoBoundFactor" value="1" comment="Multiply viscosity value with boundary (default=1)" />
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
            <parameter key="TimeMax" value="10.0" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.1" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 20%" />
            </simulationdomain>
        </parameters>
        <particles np="445161" nb="106722" nbf="64600" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-0.025" y="-0.025" z="-0.025" />
                    <posmax x="16.025" y="6.025" z="5.925" />
                </positions>
                <fixed count="64600" id="0-64599" mkcount="1" mkvalues="30" />
                <moving count="23600" id="64600-88199" mkcount="1" mkvalues="20" />
                <floating count="18522" id="88200-106721" mkcount="1" mkvalues="60" />
                <fluid count="338439" id="106722-445160" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="20" mk="30" begin="0" count="64600" />
            <moving mkbound="10" mk="20" begin="64600" count="23600" refmotion="0" />
            <floating mkbound="50" mk="60" begin="88200" count="18522">
                <massbody value="10000" units_comment="kg" />
                <masspart value="1" units_comment="kg" />
                <center x="11" y="3" z="4" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="7333.33" v12="6.21466e-13" v13="-9.35076e-15" />
                    <values v21="6.21466e-13" v22="7333.33" v23="8.05604e-14" />
                    <values v31="-9.35076e-15" v32="8.05604e-14" v33="7333.33" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="106722" count="338439" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.1" units_comment="metres (m)" />
            <h value="0.17320508076" units_comment="metres (m)" />
            <b value="2746800" units_comment="Pascal (Pa)" />
            <massbound value="0.5" units_comment="kg" />
            <massfluid value="1" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" finish="100" />
                <mvrectsinu id="1" duration="50" anglesunits="degrees">
                    <freq x="0.3" y="0" z="0" units_comment="1/s" />
                    <ampl x="0.5" y="0" z="0" units_comment="metres (m)" />
                </mvrectsinu>
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseFloating__Dp.vtk" mk="20,30,60" mkbound="10,20,50" />
            <vtkfile name="CaseFloating__Actual.vtk" mk="20,30,60" mkbound="10,20,50" />
        </vtkout>
    </execution>
</case>
