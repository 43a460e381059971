<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:11">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <rhopgradient value="2" comment="Initial density gradient 1:Rhop0, 2:Water column, 3:Max. water height (default=2)" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="2" auto="false" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.5" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.05" units_comment="metres (m)">
                <pointmin x="-3" y="-1" z="-1" />
                <pointmax x="3" y="2" z="11" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="0" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.0" y="0.0" z="8.8" />
                        <size x="0.75" y="1.0" z="0.2" />
                    </drawbox>
                    <shapeout file="Domain" />
                    <setmkbound mk="1" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="0.70" y="0.25" z="9.0" />
                        <size x="0.5" y="0.5" z="0.5" />
                    </drawbox>
                    <shapeout file="Jumper" />
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="1" relativeweight="1.0" property="pvc" />
        </floatings>
        <properties>
            <propertyfile file="Floating_Materials.xml" path="materials" />
            <links>
                <link mkbound="0" property="pvc" comment="Property for the fixed bound" />
            </links>
        </properties>
    </casedef>
    <execution>
        <special>
            <chrono>
                <_savedata value="0.05" comment="Saves CSV with data exchange for each time interval (0=all steps)" />
                <schemescale value="1" comment="Scale used to create the initial scheme of Chrono objects (default=1)" />
                <collision activate="true">
                    <distancedp value="0.5" comment="Allowed collision overlap according Dp (default=0.5)" />
                    <contactmethod value="0" comment="Contact method type. 0:NSC (Non Smooth Contacts), 1:SMC (SMooth Contacts). (default=0)" />
                </collision>
                <bodyfixed id="Domain" mkbound="0" modelfile="AutoActual" />
                <bodyfloating id="Jumper" mkbound="1" modelfile="AutoActual" />
                <link_linearspring idbody1="Domain" idbody2="Jumper">
                    <point_fb1 x="0.95" y="0.5" z="10" comment="Point in body 1" />
                    <point_fb2 x="0.95" y="0.5" z="9.5" comment="Point in body 2" />
                    <stiffness value="1000" comment="Stiffnes [N/m]" />
                    <damping value="100" comment="Damping [Ns/m]" />
                    <rest_length value="3" comment="Spring equilibrium length [m]" />
                    <savevtk>
                        <_nside value="16" comment="number of sections for each revolution. 0=not saved, 1=line (default=16)" />
                        <radius value="3" comment="spring radius (default=3)" />
                        <length value="1.5" comment="length for each revolution (default=1)" />
                    </savevtk>
                </link_linearspring>
            </chrono>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
            <parameter key="ViscoBoundFactor" value="0" comment="Multiply viscosity value with boundary (default=1)" />
            <parameter key="DensityDT" value="0" comment="Density Diffusion Term 0:None, 1:Molteni, 2:Fourtakas, 3:Fourtakas(full) (default=0)" />
            <parameter key="DensityDTvalue" value="0.1" comment="DDT value (default=0.1)" />
            <parameter key="Shifting" value="0" comment="Shifting mode 0:None, 1:Ignore bound, 2:Ignore fixed, 3:Full (default=0)" />
            <parameter key="ShiftCoef" value="-2" comment="Coefficient for shifting computation (default=-2)" />
            <parameter key="ShiftTFS" value="0" comment="Threshold to detect free surface. Typically 1.5 for 2D and 2.75 for 3D (default=0)" />
            <parameter key="RigidAlgorithm" value="3" comment="Rigid Algorithm 0:collision-free, 1:SPH, 2:DEM, 3:Chrono (default=1)" />
            <parameter key="FtPause" value="0.0" comment="Time to freeze the floatings at simulation start (warmup) (default=0)" units_comment="seconds" />
            <parameter key="CoefDtMin" value="0.05" comment="Coefficient to calculate minimum time step dtmin=coefdtmin*h/speedsound (default=0.05)" />
            <parameter key="DtIni" value="0" comment="Initial time step. Use 0 to defult use (default=h/speedsound)" units_comment="seconds" />
            <parameter key="DtMin" value="0" comment="Minimum time step. Use 0 to defult use (default=coefdtmin*h/speedsound)" units_comment="seconds" />
            <parameter key="DtFixed" value="0" comment="Fixed Dt value. Use 0 to disable (default=disabled)" units_comment="seconds" />
            <parameter key="DtFixedFile" value="NONE" comment="Dt values are loaded from file. Use NONE to disable (default=disabled)" units_comment="milliseconds (ms)" />
            <parameter key="DtAllParticles" value="0" comment="Velocity of particles used to calculate DT. 1:All, 0:Only fluid/floating (default=0)" />
            <parameter key="TimeMax" value="10" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.01" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="-3" y="-1" z="0" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="5" y="2" z="10" />
            </simulationdomain>
        </parameters>
        <particles np="2989" nb="2989" nbf="1658" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="0" y="0" z="8.8" />
                    <posmax x="1.2" y="1" z="9.5" />
                </positions>
                <fixed count="1658" id="0-1657" mkcount="1" mkvalues="10" />
                <floating count="1331" id="1658-2988" mkcount="1" mkvalues="11" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="1658" property="pvc" />
            <floating mkbound="1" mk="11" begin="1658" count="1331" property="pvc">
                <massbody value="166.375" units_comment="kg" />
                <masspart value="0.125" units_comment="kg" />
                <center x="0.95" y="0.5" z="9.25" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="8.31875" v12="-1.35308e-16" v13="8.93383e-17" />
                    <values v21="-1.35308e-16" v22="8.31875" v23="-7.45931e-17" />
                    <values v31="8.93383e-17" v32="-7.45931e-17" v33="8.31875" />
                </inertia>
            </floating>
            <properties>
                <links>
                    <link mk="10-11" property="pvc" />
                </links>
                <property name="pvc">
                    <Young_Modulus value="3000000000.0" comment="Young Modulus (N/m2)" />
                    <PoissonRatio value="0.30" comment="Poisson Ratio (-)" />
                    <Restitution_Coefficient value="0.60" comment="Restitution Coefficient (-)" />
                    <Kfric value="0.45" comment="Kinetic friction coefficient" />
                </property>
            </properties>
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.05" units_comment="metres (m)" />
            <h value="0.12990381057" units_comment="metres (m)" />
            <b value="228571.42857" units_comment="Pascal (Pa)" />
            <massbound value="0.125" units_comment="kg" />
            <massfluid value="0.125" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion />
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseBungieJump_Domain_Actual.vtk" mk="10" mkbound="0" />
            <vtkfile name="CaseBungieJump_Jumper_Actual.vtk" mk="11" mkbound="1" />
        </vtkout>
    </execution>
</case>
