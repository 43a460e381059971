<?xml version="1.0" encoding="UTF-8" ?>
<case app="GenCase v5.4.354.01 (07-04-2025)" date="24-12-2026 16:35:00">
    <casedef>
        <constantsdef>
            <gravity x="0" y="0" z="-9.81" comment="Gravitational acceleration" units_comment="m/s^2" />
            <rhop0 value="1000" comment="Reference density of the fluid" units_comment="kg/m^3" />
            <hswl value="0" auto="true" comment="Maximum still water level to calculate speedofsound using coefsound" units_comment="metres (m)" />
            <gamma value="7" comment="Polytropic constant for water used in the state equation" />
            <speedsystem value="0" auto="true" comment="Maximum system speed (by default the dam-break propagation is used)" />
            <coefsound value="20" comment="Coefficient to multiply speedsystem" />
            <speedsound value="0" auto="true" comment="Speed of sound to use in the simulation (by default speedofsound=coefsound*speedsystem)" />
            <coefh value="1.2" comment="Coefficient to calculate the smoothing length (h=coefh*sqrt(3*dp^2) in 3D)" />
            <cflnumber value="0.2" comment="Coefficient to multiply dt" />
        </constantsdef>
        <mkconfig boundcount="230" fluidcount="9">
            <mkorientfluid mk="0" orient="Xyz" />
        </mkconfig>
        <geometry>
            <definition dp="0.2" units_comment="metres (m)">
                <!-- <pointmin x="-5.5" y="0" z="-1" /> -->
                <!-- <pointmax x="10" y="0" z="1.0" /> -->
                <pointmin x="-60" y="-10" z="-10" />
                <pointmax x="100" y="10" z="15" />
            </definition>
            <commands>
                <mainlist>
                    <setshapemode>real | dp | bound</setshapemode>
                    <setdrawmode mode="full" />
                    <setmkbound mk="50" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-2" y="-1.5" z="-1" />
                        <size x="4" y="3" z="2" />
                    </drawbox>
                    <shapeout file="Floater" reset="true" />
                    <setmkbound mk="10" />
                    <drawbox>
                        <boxfill>solid</boxfill>
                        <point x="-30.5" y="-8" z="-8" />
                        <size x="0.5" y="16" z="15" />
                    </drawbox>
                    <shapeout file="Piston" reset="true" />
                    <setmkbound mk="0" />
                    <drawprism mask="5 | 6">
                        <point x="80" y="-8" z="7" />
                        <point x="10" y="-8" z="-8" />
                        <point x="-40" y="-8" z="-8" />
                        <point x="-40" y="-8" z="7" />
                        <point x="80" y="8" z="7" />
                        <point x="10" y="8" z="-8" />
                        <point x="-40" y="8" z="-8" />
                        <point x="-40" y="8" z="7" />
                    </drawprism>
                    <shapeout file="Tank" reset="true" />
                    <setmkfluid mk="0" />
                    <fillbox x="0" y="0" z="-7">
                        <modefill>void</modefill>
                        <point x="-100" y="-20" z="-10" />
                        <size x="200" y="40" z="10" />
                    </fillbox>
                </mainlist>
            </commands>
        </geometry>
        <floatings>
            <floating mkbound="50" relativeweight="0.5" />
        </floatings>
        <motion>
            <objreal ref="10">%% No movement is pre-assigned to the piston
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
    </casedef>
    <execution>
        <special>
            <wavepaddles>% To use a wavemaker for automatic wave generation
                <piston>% To define the piston-type wavemaker for regular wave generation
                    <mkbound value="10" comment="Mk-Bound of selected particles" />
                    <waveorder value="2" comment="Order wave generation 1:1st order, 2:2nd order (def=1)" />% To define the wave order for regular wave generation
                    <start value="0" comment="Start time (def=0)" />% Instant when the piston-type wavemaker starts to move
                    <duration value="0" comment="Movement duration, Zero is the end of simulation (def=0)" />% Duration of the piston-type wavemaker moving
                    <depth value="8" comment="Fluid depth (def=0)" />% Water depth at the wavemaker position
                    <pistondir x="1" y="0" z="0" comment="Movement direction (def=(1,0,0))" />% Direction of the piston-type wavemaker in X,Y,Z.
                    <waveheight value="2" comment="Wave height" />% Mean wave hieght to be generated
                    <waveperiod value="10" comment="Wave period" />% Wave period to be generated
                    <phase value="0" comment="Initial wave phase in function of PI (def=0)" />% Phase to define the initial movement in the sinusoidal
                    <ramp value="1" comment="Periods of ramp (def=0)" />% Application of a transient mode(ramp) to the initial displacement (as function of wave period)
                    <savemotion periods="20" periodsteps="20" xpos="50" zpos="-2" comment="Saves motion data. xpos and zpos are optional. zpos=-depth of the measuring point" />%% Saves theoretical elevation and orbital velocities (for 1st and 2nd order) at a given position (xpos and zpos)
                </piston>
            </wavepaddles>
            <moorings>
                <savevtk_moorings value="true" comment="Saves vtk with moorings (default=true)" />
                <savecsv_points value="true" comment="Saves csv with link points (default=true)" />
                <savevtk_points value="false" comment="Saves vtk with link points (default=false)" />
                <mooredfloatings>
                    <floating mkbound="50" comment="Mkbound of the Floating body the mooring is linked to" />
                </mooredfloatings>
                <moordyn comment="MoorDyn configuration">%Loads the next configuration
                    <solverOptions>
                        <waterDepth value="8" comment="Water depth" units_comment="m" />
                        <freesurface value="0" comment="Z position of the water free surface.(default=0)" />
                        <kBot value="3.0e6" comment="Bottom stiffness constant. (default=3.0e6)" units_comment="Pa/m" />
                        <cBot value="3.0e5" comment="Bottom damping constant. (default=3.0e5)" units_comment="Pa*s/m" />
                        <dtM value="0.0002" comment="Desired mooring model time step. (default=0.0001)" />
                        <waveKin value="0" comment="Wave kinematics flag ( 0: neglect [the only option currently supported] ). (default=0)" />
                        <writeUnits value="yes" comment="Write units line. value=[yes|no]. (default=yes)" />
                        <frictionCoefficient value="0" comment="General bottom friction coefficient, as a start. (default=0.0)" />
                        <fricDamp value="200" comment="Damping coefficient used to model the friction with speeds near zero. (default=200.0)" />
                        <statDynFricScale value="1.0" comment="Ratio between static and dynamic friction (mu_static/mu_dynamic). (default=1.0)" />
                        <dtIC value="1.0" comment="Period to analyse convergence of dynamic relaxation for initial conditions. (default=1.0)" units_comment="s" />
                        <cdScaleIC value="2" comment="Factor by which to scale drag coefficients during dynamic relaxation IC generation. (default=5)" />
                        <threshIC value="0.001" comment="Convergence threshold for for initial conditions. (default=0.001)" />
                        <tmaxIC value="4" comment="Max time for initial conditions generation without convergence.(default=10)" units_comment="s" />
                    </solverOptions>
                    <bodies>
                        <body ref="50" comment="Floating driven structure to attach mooring lines." />
                    </bodies>
                    <lines>
                        <linedefault comment="Shared properties for each line.">
                            <ea value="15E3" comment="Line stiffness, product of elasticity modulus and cross-sectional area." units_comment="N" />
                            <diameter value="0.05" comment="Volume-equivalent diameter of the line." units_comment="m" />
                            <massDenInAir value="16.86" comment="Mass per unit length of the line." units_comment="kg/m" />
                            <ba value="-0.8" comment="Line internal damping (BA/-zeta). (default=-0.8)" units_comment="Ns" />
                            <can value="1.0" comment="Transverse added mass coefficient (with respect to line displacement). (default=1.0)" />
                            <cat value="0.0" comment="Tangential added mass coefficient (with respect to line displacement). (default=0.0)" />
                            <cdn value="1.6" comment="Transverse drag coefficient (with respect to frontal area, d*l). (default=1.6)" />
                            <cdt value="0.05" comment="Tangential drag coefficient (with respect to surface area, π*d*l). (default=0.05)" />
                            <outputFlags value="p" comment="Node output properties.(default=-) [-:None|p:Positions|v:Telocities|U:Wave Velocities|t:Tension|D:Hydrodynamic Drag Force|c=Internal Damping|s:Strain of each segment|d: rate of strain of each segment]" />
                        </linedefault>
                        <line>%line 0
                            <vesselconnection bodyref="50" x="-2" y="1.5" z="-1" />
                            <fixconnection x="-6" y="5.5" z="-8" />
                            <length value="9.8" comment="(m)" />
                            <segments value="20" />
                        </line>
                        <line>%line 1
                            <vesselconnection bodyref="50" x="-2" y="-1.5" z="-1" />
                            <fixconnection x="-6" y="-5.5" z="-8" />
                            <length value="9.8" comment="Water depth" units_comment="m" />
                            <segments value="20" />
                        </line>
                        <line>%line 2
                            <vesselconnection bodyref="50" x="2" y="1.5" z="-1" />
                            <fixconnection x="6" y="5.5" z="-8" />
                            <length value="9.8" comment="Water depth" units_comment="m" />
                            <segments value="20" />
                        </line>
                        <line>%line 3
                            <vesselconnection bodyref="50" x="2" y="-1.5" z="-1" />
                            <fixconnection x="6" y="-5.5" z="-8" />
                            <length value="9.8" comment="Water depth" units_comment="m" />
                            <segments value="20" />
                        </line>
                    </lines>
                    <output comment="Output data properties for each line.">
                        <time startTime="0" endTime="60" dtOut="0.01" comment="Time options to save data. (default: startTime=0; endTime=0; dtOut=0.01 )" />
                        <tension type="all" comment="Stores tensions at the connections. type=[fixed|vessel|all]. (default: type=all)" />
                        <position type="fixed" comment="Stores positions at the connections. type=[fixed|vessel|all]. (default: type=all)" />
                    </output>
                </moordyn>
            </moorings>
        </special>
        <parameters>
            <parameter key="SavePosDouble" value="0" comment="Saves particle position using double precision (default=0)" />
            <parameter key="StepAlgorithm" value="2" comment="Step Algorithm 1:Verlet, 2:Symplectic (default=1)" />
            <parameter key="VerletSteps" value="40" comment="Verlet only: Number of steps to apply Euler timestepping (default=40)" />
            <parameter key="Kernel" value="2" comment="Interaction Kernel 1:Cubic Spline, 2:Wendland (default=2)" />
            <parameter key="ViscoTreatment" value="1" comment="Viscosity formulation 1:Artificial, 2:Laminar+SPS (default=1)" />
            <parameter key="Visco" value="0.01" comment="Viscosity value" />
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
            <parameter key="TimeMax" value="50" comment="Time of simulation" units_comment="seconds" />
            <parameter key="TimeOut" value="0.1" comment="Time out data" units_comment="seconds" />
            <parameter key="PartsOutMax" value="1" comment="**DEPRECATED** %/100 of fluid particles allowed to be excluded from domain (default=1)" units_comment="decimal" />
            <parameter key="RhopOutMin" value="700" comment="Minimum rhop valid (default=700)" units_comment="kg/m^3" />
            <parameter key="RhopOutMax" value="1300" comment="Maximum rhop valid (default=1300)" units_comment="kg/m^3" />
            <simulationdomain comment="Defines domain of simulation (default=Uses minimum and maximum position of the generated particles)">
                <posmin x="default" y="default" z="default" comment="e.g.: x=0.5, y=default-1, z=default-10%" />
                <posmax x="default" y="default" z="default + 50%" />
            </simulationdomain>
        </parameters>
        <particles np="1031787" nb="139977" nbf="118506" mkboundfirst="10" mkfluidfirst="1">
            <_summary>
                <positions units_comment="metres (m)">
                    <posmin x="-40" y="-8" z="-8" />
                    <posmax x="80" y="8" z="7" />
                </positions>
                <fixed count="118506" id="0-118505" mkcount="1" mkvalues="10" />
                <moving count="17775" id="118506-136280" mkcount="1" mkvalues="20" />
                <floating count="3696" id="136281-139976" mkcount="1" mkvalues="60" />
                <fluid count="891810" id="139977-1031786" mkcount="1" mkvalues="1" />
            </_summary>
            <fixed mkbound="0" mk="10" begin="0" count="118506" />
            <moving mkbound="10" mk="20" begin="118506" count="17775" refmotion="0" />
            <floating mkbound="50" mk="60" begin="136281" count="3696">
                <massbody value="14784" units_comment="kg" />
                <masspart value="8" units_comment="kg" />
                <center x="-1.53797e-17" y="0.1" z="6.45948e-16" units_comment="metres (m)" />
                <inertia units_comment="kg*m^2">
                    <values v11="18480" v12="-9.98313e-13" v13="1.77636e-15" />
                    <values v21="-9.98313e-13" v22="27596.8" v23="7.4607e-14" />
                    <values v31="1.77636e-15" v32="7.4607e-14" v33="34249.6" />
                </inertia>
            </floating>
            <fluid mkfluid="0" mk="1" begin="139977" count="891810" />
        </particles>
        <constants>
            <data2d value="false" />
            <gravity x="0" y="0" z="-9.81" units_comment="m/s^2" />
            <cflnumber value="0.2" />
            <gamma value="7" />
            <rhop0 value="1000" units_comment="kg/m^3" />
            <dp value="0.2" units_comment="metres (m)" />
            <h value="0.41569219382" units_comment="metres (m)" />
            <b value="4933028.5714" units_comment="Pascal (Pa)" />
            <massbound value="8" units_comment="kg" />
            <massfluid value="8" units_comment="kg" />
        </constants>
        <uservars>
            <varnum name="VResId" value="0" />
        </uservars>
        <motion>
            <objreal ref="0">
                <begin mov="1" start="0" />
                <mvnull id="1" />
            </objreal>
        </motion>
        <vtkout mkboundfirst="10" mkfluidfirst="1">
            <vtkfile name="CaseMoorings3D_RealScale_Floater_Dp.vtk" mk="60" mkbound="50" />
            <vtkfile name="CaseMoorings3D_RealScale_Floater_Actual.vtk" mk="60" mkbound="50" />
            <vtkfile name="CaseMoorings3D_RealScale_Piston_Dp.vtk" mk="20" mkbound="10" />
            <vtkfile name="CaseMoorings3D_RealScale_Piston_Actual.vtk" mk="20" mkbound="10" />
            <vtkfile name="CaseMoorings3D_RealScale_Tank_Dp.vtk" mk="10" mkbound="0" />
            <vtkfile name="CaseMoorings3D_RealScale_Tank_Actual.vtk" mk="10" mkbound="0" />
        </vtkout>
    </execution>
</case>
