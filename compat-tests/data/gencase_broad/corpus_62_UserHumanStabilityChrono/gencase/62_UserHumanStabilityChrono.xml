<!-- Case name: including_human -->
<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:37:06">
    <casedef>
        <constantsdef>
            <gravity x="0.0" y="0.0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000.0" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)." units_comment="-" />
            <hswl value="0.0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7.0" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0.0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20.0" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0.0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.2" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
            <h value="0.0" auto="true" units_comment="metres (m)" />
            <b value="0.0" auto="true" units_comment="Pascal (Pa)" />
            <massbound value="0" auto="true" units_comment="kg" />
            <massfluid value="0" auto="true" units_comment="kg" />
        </constantsdef>
        <mkconfig boundcount="241" fluidcount="9" />
        <geometry>
            <definition dp="0.01" comment="Initial inter-particle distance" units_comment="metres (m)">
                <pointref x="0.0" y="0.0" z="0.0" />
                <pointmin x="-0.02" y="-0.92" z="-0.02" />
                <pointmax x="2.02" y="0.92" z="1.8" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>actual | dp | bound</setshapemode>
                    <setmkbound mk="1" />
                    <drawfilestl file="./transformed_body_3_facing.stl" objname="child" autofill="true" advanced="false" reverse="false">
                        <drawscale x="0.7" y="0.7" z="0.7" />
                        <drawmove x="0.0" y="0.0" z="0.002" />
                        <drawrotate angx="0.0" angy="0.0" angz="0.0" />
                    </drawfilestl>
                    <move x="0.0" y="-0.9" z="0.0" />
                    <setmkfluid mk="0" />
                    <fillbox x="0.175" y="0.9" z="0.2" objname="Water">
                        <modefill>void</modefill>
                        <point x="0" y="0" z="0" />
                        <size x="0.25" y="1.8" z="0.4" />
                    </fillbox>
                    <matrixreset />
                    <setmkbound mk="0" />
                    <setdrawmode mode="face" />
                    <drawbox objname="BCs">
                        <boxfill>bottom</boxfill>
                        <layers vdp="" />
                        <point x="0.0" y="-0.88" z="0.0" />
                        <size x="2.0" y="1.76" z="1.8" />
                    </drawbox>
                    <shapeout file="" />
                </mainlist>
            </commands>
        </geometry>
        <properties>
            <propertyfile file="materials.xml" path="materials" />
            <links>
                <link mkbound="0" property="concrete" />
                <link mkbound="1" property="concrete" />
            </links>
        </properties>
        <floatings>
            <floating mkbound="1" rhopbody="1040.0" property="" />
        </floatings>
    </casedef>
    <execution>
        <special>
            <initialize />
            <inout>
                <memoryresize size0="2.0" size="4.0" comment="Initial memory resize (size0) and the following memory resizes according to initial inlet/outlet particles (default=2 and 4)" />
                <determlimit value="1e+3" comment="Use 1e-3 for first_order or 1e+3 for zeroth_order (default=1e+3)" />
                <extrapolatemode value="1" comment="Calculation mode for rhop and velocity extrapolation from ghost nodes 1:fast-single, 2:single, 3:double (default=1)" />
                <refillingrate value="10.0" comment="Advanced refilling rate to increase performance (default=10)" />
                <inoutzone>
                    <refilling value="1" comment="Refilling mode. 0:Simple full, 1:Simple below zsurf, 2:Advanced for reverse flows (very slow) (default=1)" />
                    <inputtreatment value="2" comment="Treatment of fluid entering the zone. 0:No changes, 1:Convert fluid (necessary for outlet), 2:Remove fluid (recommended for inlet)" />
                    <layers value="4" comment="Number of inlet/outlet particle layers" />
                    <zone3d comment="Input zone for 3D simulations">
                        <box>
                            <point x="0.16" y="-0.85" z="0.01" />
                            <size x="0.0" y="1.7" z="0.4" />
                            <direction x="1.0" y="0.0" z="0.0" />
                        </box>
                    </zone3d>
                    <imposevelocity mode="0" comment="Imposed velocity 0:fixed value, 1:variable value, 2:Extrapolated value 3:Interpolated value(default=0)">
                        <flowvelocity active="false" units="l/s" ratio="1.0" comment="Velocity values are read as flow (units=l/s, gal/s or gal/min) and ratio is used to compute particle volume (ratio*dp^3." />
                        <velocity v="1.2" comment="Uniform velocity" units_comment="m/s" />
                    </imposevelocity>
                    <imposerhop mode="2" comment="Outlet rhop 0:Imposed fixed value, 1:Hydrostatic, 2:Extrapolated from ghost nodes (default=0)" />
                    <imposezsurf mode="0" comment="Inlet Z-surface 0:Imposed fixed value, 1:Imposed variable value, 2:Calculated from fluid domain (default=0)">
                        <zsurf value="0.4" comment="Characteristic inlet Z-surface (used for Hydrostatic option)" units_comment="m" />
                        <remove value="false" comment="Removes particles above the Zsurf limit (default=false)" />
                    </imposezsurf>
                </inoutzone>
            </inout>
            <chrono>
                <collision activate="true">
                    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
                    <contactmethod value="0" comment="Contact method type. 0:NSC (Non Smooth Contacts), 1:SMC (SMooth Contacts). (default=0)" />
                </collision>
                <bodyfloating id="child" mkbound="1" modelfile="AutoActual" modelnormal="original" />
                <bodyfixed id="BCs" mkbound="0" modelfile="AutoActual" modelnormal="invert" />
            </chrono>
            <gauges />
            <outputparts preselection="all" comment="Initial selection: all or none">
                <ignore nparts="0" comment="Ignore filters every nparts output files (default=0)" />
            </outputparts>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="Boundary" value="1" comment="Boundary method 1:DBC, 2:mDBC (default=1)" />
            <parameter key="SlipMode" value="1" comment="Slip mode for mDBC 1:DBC vel=0, 2:No-slip (default=1)" />
            <parameter key="NoPenetration" value="1" comment="No-Penetration active 0:Off, 1:On (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.02" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="1.0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="2" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2.0" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0.0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="ShiftAdvCoef" value="-0.01" comment="Coefficient for advanced shifting computation (default=-0.01)" />
            <parameter key="ShiftAdvALE" value="0.0" comment="ALE formulation for advanced shifting  (default=0)" />
            <parameter key="ShiftAdvNCPress" value="0.0" comment="Non conservative pressure formulation for advanced shifting (default=0)" />
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 1:SPH, 2:DEM, 3:CHRONO (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="#DtIni" value="0.0001" comment="Initial time step (default=h/speedsound)" units_comment="seconds" />
            <parameter key="#DtMin" value="1e-05" comment="Minimum time step (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="0.10" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.05" comment="Time out data" units_comment="seconds" />
            <parameter key="MinFluidStop" value="0.0" comment="Minimum proportion of initial fluid particles to continue the simulation 0:Never stops, 0.1:Stops when fluid drops to 10%. (default=0)" />
            <parameter key="RhopOutMin" value="700.0" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300.0" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default - 10%" y="default - 10%" z="default - 10%" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default + 10%" y="default + 10%" z="default + 10%" />
            </simulationdomain>
        </parameters>
        <particles np="232447" nb="64903" nbf="35577" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="-0.89" z="0" />
                    <posmax x="2" y="0.89" z="1.16" />
                </positions>
                <fixed count="35577" id="0-35576" mkcount="1" mkvalues="10" />
                <floating count="29326" id="35577-64902" mkcount="1" mkvalues="11" />
                <fluid count="167544" id="64903-232446" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="35577" property="concrete" />
            <floating mkbound="1" mk="11" begin="35577" count="29326" property="concrete">
                <massbody value="30.499" units_comment="kg" />
                <masspart value="0.001" units_comment="kg" />
                <center x="0.800044" y="0.000364864" z="0.664201" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="2.56185" v12="-0.00231455" v13="-0.0058833" />
                    <values v21="-0.00231455" v22="2.16894" v23="0.00106678" />
                    <values v31="-0.0058833" v32="0.00106678" v33="0.501159" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="64903" count="167544" />
            <properties>
                <links>
                    <link mk="10-11" property="concrete" />
                </links>
                <property name="concrete">
                    <Young_Modulus value="30000000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.35" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.25" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.55" comment="Kinetic friction coefficient" />
                </property>
            </properties>
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.01" units_comment="metres (m)" />
            <h value="0.020784609691" units_comment="metres (m)" />
            <b value="549360" units_comment="Pascal (Pa)" />
            <massbound value="0.001" units_comment="kg" />
            <massfluid value="0.001" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="62_UserHumanStabilityChrono__Dp.vtk" mk="10-11" mkbound="0-1" />
            <vtkfile name="62_UserHumanStabilityChrono__Actual.vtk" mk="10-11" mkbound="0-1" />
        </vtkout>
    </execution>
</case>
